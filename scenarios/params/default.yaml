# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1;
# autoregressive emissions, run-length classes from 1, 2, 4, 8, 16, 32 ticks; the no-evidence symbols
# unobserved, idle and no_reference tied across latents;
# per-action tables (emissions, detection, onset) smoothed towards each type's). Samples per estimate:
#   models.vision.cpt.success: 43527
#   models.vision.cpt.failure: 2003
#   models.vision.next.success: 42690
#   models.vision.next.failure: 1958
#   models.vision.prior: 335
#   models.vision.onset: 503
#   models.vision.recovery: 44
#   models.vision.detection.success: 114
#   models.vision.detection.failure: 35
#   models.vision.by_action.move-to-obj.cpt.success: 9931
#   models.vision.by_action.move-to-obj.cpt.failure: 88
#   models.vision.by_action.move-to-obj.next.success: 9649
#   models.vision.by_action.move-to-obj.next.failure: 86
#   models.vision.by_action.move-to-obj.detection.success: 50
#   models.vision.by_action.move-to-obj.detection.failure: 21
#   models.vision.by_action.observe.cpt.success: 4975
#   models.vision.by_action.observe.cpt.failure: 692
#   models.vision.by_action.observe.next.success: 4832
#   models.vision.by_action.observe.next.failure: 659
#   models.vision.by_action.observe.onset: 143
#   models.vision.by_action.pick-up.cpt.success: 12231
#   models.vision.by_action.pick-up.cpt.failure: 525
#   models.vision.by_action.pick-up.next.success: 12020
#   models.vision.by_action.pick-up.next.failure: 523
#   models.vision.by_action.pick-up.onset: 213
#   models.vision.by_action.pick-up.detection.success: 40
#   models.vision.by_action.pick-up.detection.failure: 4
#   models.vision.by_action.put-down.cpt.success: 2595
#   models.vision.by_action.put-down.cpt.failure: 525
#   models.vision.by_action.put-down.next.success: 2556
#   models.vision.by_action.put-down.next.failure: 517
#   models.vision.by_action.put-down.onset: 36
#   models.vision.by_action.put-down.detection.success: 0
#   models.vision.by_action.put-down.detection.failure: 6
#   models.vision.by_action.stack.cpt.success: 13795
#   models.vision.by_action.stack.cpt.failure: 173
#   models.vision.by_action.stack.next.success: 13633
#   models.vision.by_action.stack.next.failure: 173
#   models.vision.by_action.stack.onset: 111
#   models.vision.by_action.stack.detection.success: 24
#   models.vision.by_action.stack.detection.failure: 4
#   models.vision.tick_onset: 251
#   models.gripper.cpt.success: 29434
#   models.gripper.cpt.failure: 2341
#   models.gripper.next.success: 28876
#   models.gripper.next.failure: 2294
#   models.gripper.prior: 240
#   models.gripper.onset: 321
#   models.gripper.recovery: 44
#   models.gripper.detection.success: 61
#   models.gripper.detection.failure: 44
#   models.gripper.by_action.move-to-loc.cpt.success: 3195
#   models.gripper.by_action.move-to-loc.cpt.failure: 53
#   models.gripper.by_action.move-to-loc.next.success: 3108
#   models.gripper.by_action.move-to-loc.next.failure: 52
#   models.gripper.by_action.move-to-loc.onset: 88
#   models.gripper.by_action.move-to-loc.detection.success: 24
#   models.gripper.by_action.move-to-loc.detection.failure: 17
#   models.gripper.by_action.observe.cpt.success: 4102
#   models.gripper.by_action.observe.cpt.failure: 1565
#   models.gripper.by_action.observe.next.success: 3970
#   models.gripper.by_action.observe.next.failure: 1521
#   models.gripper.by_action.observe.onset: 70
#   models.gripper.by_action.pick-up.cpt.success: 12049
#   models.gripper.by_action.pick-up.cpt.failure: 707
#   models.gripper.by_action.pick-up.next.success: 11836
#   models.gripper.by_action.pick-up.next.failure: 707
#   models.gripper.by_action.pick-up.onset: 35
#   models.gripper.by_action.pick-up.detection.success: 22
#   models.gripper.by_action.pick-up.detection.failure: 22
#   models.gripper.by_action.put-down.cpt.success: 3120
#   models.gripper.by_action.put-down.cpt.failure: 0
#   models.gripper.by_action.put-down.next.success: 3073
#   models.gripper.by_action.put-down.next.failure: 0
#   models.gripper.by_action.put-down.onset: 47
#   models.gripper.by_action.put-down.detection.success: 6
#   models.gripper.by_action.put-down.detection.failure: 0
#   models.gripper.by_action.stack.cpt.success: 6968
#   models.gripper.by_action.stack.cpt.failure: 16
#   models.gripper.by_action.stack.next.success: 6889
#   models.gripper.by_action.stack.next.failure: 14
#   models.gripper.by_action.stack.onset: 81
#   models.gripper.by_action.stack.detection.success: 9
#   models.gripper.by_action.stack.detection.failure: 5
#   models.gripper.tick_onset: 340
#   models.localization.cpt.success: 36422
#   models.localization.cpt.failure: 2252
#   models.localization.next.success: 35643
#   models.localization.next.failure: 2189
#   models.localization.prior: 240
#   models.localization.onset: 544
#   models.localization.recovery: 58
#   models.localization.detection.success: 112
#   models.localization.detection.failure: 58
#   models.localization.by_action.move-to-loc.cpt.success: 3159
#   models.localization.by_action.move-to-loc.cpt.failure: 89
#   models.localization.by_action.move-to-loc.next.success: 3071
#   models.localization.by_action.move-to-loc.next.failure: 89
#   models.localization.by_action.move-to-loc.onset: 88
#   models.localization.by_action.move-to-loc.detection.success: 17
#   models.localization.by_action.move-to-loc.detection.failure: 24
#   models.localization.by_action.move-to-obj.cpt.success: 9915
#   models.localization.by_action.move-to-obj.cpt.failure: 104
#   models.localization.by_action.move-to-obj.next.success: 9636
#   models.localization.by_action.move-to-obj.next.failure: 99
#   models.localization.by_action.move-to-obj.onset: 44
#   models.localization.by_action.move-to-obj.detection.success: 37
#   models.localization.by_action.move-to-obj.detection.failure: 34
#   models.localization.by_action.observe.cpt.success: 3608
#   models.localization.by_action.observe.cpt.failure: 2059
#   models.localization.by_action.observe.next.success: 3490
#   models.localization.by_action.observe.next.failure: 2001
#   models.localization.by_action.observe.onset: 118
#   models.localization.by_action.pick-up.cpt.success: 12756
#   models.localization.by_action.pick-up.cpt.failure: 0
#   models.localization.by_action.pick-up.next.success: 12543
#   models.localization.by_action.pick-up.next.failure: 0
#   models.localization.by_action.pick-up.onset: 213
#   models.localization.by_action.pick-up.detection.success: 44
#   models.localization.by_action.pick-up.detection.failure: 0
#   models.localization.by_action.stack.cpt.success: 6984
#   models.localization.by_action.stack.cpt.failure: 0
#   models.localization.by_action.stack.next.success: 6903
#   models.localization.by_action.stack.next.failure: 0
#   models.localization.by_action.stack.onset: 81
#   models.localization.by_action.stack.detection.success: 14
#   models.localization.by_action.stack.detection.failure: 0
#   models.localization.tick_onset: 320
#   models.external.cpt.success: 33317
#   models.external.cpt.failure: 2109
#   models.external.next.success: 32602
#   models.external.next.failure: 2070
#   models.external.prior: 240
#   models.external.onset: 475
#   models.external.recovery: 39
#   models.external.detection.success: 92
#   models.external.detection.failure: 37
#   models.external.by_action.move-to-obj.cpt.success: 9821
#   models.external.by_action.move-to-obj.cpt.failure: 198
#   models.external.by_action.move-to-obj.next.success: 9537
#   models.external.by_action.move-to-obj.next.failure: 198
#   models.external.by_action.move-to-obj.onset: 44
#   models.external.by_action.move-to-obj.detection.success: 56
#   models.external.by_action.move-to-obj.detection.failure: 15
#   models.external.by_action.observe.cpt.success: 4531
#   models.external.by_action.observe.cpt.failure: 1136
#   models.external.by_action.observe.next.success: 4392
#   models.external.by_action.observe.next.failure: 1099
#   models.external.by_action.observe.onset: 139
#   models.external.by_action.pick-up.cpt.success: 12034
#   models.external.by_action.pick-up.cpt.failure: 722
#   models.external.by_action.pick-up.next.success: 11822
#   models.external.by_action.pick-up.next.failure: 721
#   models.external.by_action.pick-up.onset: 212
#   models.external.by_action.pick-up.detection.success: 26
#   models.external.by_action.pick-up.detection.failure: 18
#   models.external.by_action.stack.cpt.success: 6931
#   models.external.by_action.stack.cpt.failure: 53
#   models.external.by_action.stack.next.success: 6851
#   models.external.by_action.stack.next.failure: 52
#   models.external.by_action.stack.onset: 80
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
emissions: autoregressive
run_bins: [1, 2, 4, 8, 16, 32]  # run-length classes of the next-symbol tables, by lower edge [ticks]
threshold: 0.5
carry_belief: true
detection_checks: [effect, pose, held, grip, still, seen]

features:
  position_tolerance_m: 0.05
  shift_agreement_m: 0.04
  min_grip_force_N: 2
  closed_gap_m: 0.01
  finger_hold_tolerance_m: 0.025
  markers_frame: true

baselines:
  flat_ticks_per_action: 20

probability_maps:  # calibrated probability = sigmoid(slope * logit(score) + intercept), the
                   # scores first conditioned on some model having failed when `conditioned`
  exact: {slope: 0.600762788552, intercept: -1.18541840736}
  paper: {slope: 0.551613454472, intercept: -0.932259250946, conditioned: true}
  flat: {slope: 0.910083168041, intercept: -1.30955253121, conditioned: true}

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
    evidence_weight: 1
    cpt:
      success: {unobserved: 0.531927975406, detected: 0.403210159661, displaced: 0.0258444676156, unrecognised: 0.0121245650542, missing: 0.0268928322632}
      failure: {unobserved: 0.531927975406, detected: 0.0487324344371, displaced: 0.000601634993051, unrecognised: 0.417534685177, missing: 0.0012032699861}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0333333333333, pose: 0.283333333333, held: 0.275, grip: 0.108333333333, still: 0.183333333333, seen: 0.116666666667}
      failure: {effect: 0.219512195122, pose: 0.0243902439024, held: 0.0243902439024, grip: 0.0243902439024, still: 0.0731707317073, seen: 0.634146341463}
    by_action:  # the emissions within these actions
      move-to-obj:
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.00112865487627, detected: 0.973784776195, displaced: 0.0147032626649, unrecognised: 0.00282341000205, missing: 0.00755989626219}
          failure: {unobserved: 0.00112865487627, detected: 0.113261676166, displaced: 3.32606574716e-05, unrecognised: 0.874453130695, missing: 0.011123277606}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.998446087249, detected: 1.63764500228e-05, displaced: 2.88996176872e-06, unrecognised: 1.22020608013e-05, missing: 0.00152244427826}
              2: {unobserved: 0.9984731324, detected: 0.000757407628086, displaced: 0.000750658315654, unrecognised: 6.10652077219e-06, missing: 1.26951352896e-05}
              4: {unobserved: 0.986415569472, detected: 0.00226615727721, displaced: 8.73009446148e-07, unrecognised: 0.0113097371583, missing: 7.66308291619e-06}
              8: {unobserved: 0.983810079777, detected: 0.0110464174218, displaced: 0.00128463624592, unrecognised: 2.09330071026e-06, missing: 0.00385677325453}
              16: {unobserved: 0.988974312979, detected: 0.000161451695975, displaced: 0.000160012988602, unrecognised: 0.00191775801761, missing: 0.00878646431915}
              32: {unobserved: 0.999176177783, detected: 1.12114835565e-06, displaced: 0.00010268924624, unrecognised: 8.35365441465e-07, missing: 0.000719176456498}
            detected:
              1: {unobserved: 0.000256308717871, detected: 0.936559257881, displaced: 0.0061930685991, unrecognised: 0.000790450629807, missing: 0.0562009141725}
              2: {unobserved: 0.00179181103619, detected: 0.98252120792, displaced: 0.0051133476064, unrecognised: 0.00182557413557, missing: 0.00874805930138}
              4: {unobserved: 6.88449768515e-05, detected: 0.986758061849, displaced: 0.0093612806991, unrecognised: 0.00378026640614, missing: 3.15460686233e-05}
              8: {unobserved: 0.000177360256422, detected: 0.99229020581, displaced: 0.00482306603283, unrecognised: 0.00270395607237, missing: 5.41182841448e-06}
              16: {unobserved: 2.10602764571e-05, detected: 0.99698425289, displaced: 5.88021308145e-07, unrecognised: 0.00299408567552, missing: 1.31372110137e-08}
              32: {unobserved: 5.13605905946e-05, detected: 0.996816152158, displaced: 9.72952569043e-09, unrecognised: 0.00313244452609, missing: 3.29957827763e-08}
            displaced:
              1: {unobserved: 0.00795276864183, detected: 0.0141415462339, displaced: 0.941320660602, unrecognised: 1.43384118332e-05, missing: 0.0365706861109}
              2: {unobserved: 0.00206582657552, detected: 0.0320278223271, displaced: 0.96353136035, unrecognised: 1.04215010775e-05, missing: 0.00236456924622}
              4: {unobserved: 0.0017493424783, detected: 7.16356597139e-05, displaced: 0.994191721125, unrecognised: 8.95445746424e-06, missing: 0.00397834627928}
              8: {unobserved: 0.00175945684824, detected: 0.00149145781393, displaced: 0.943033289182, unrecognised: 4.46423937087e-06, missing: 0.0537113319166}
              16: {unobserved: 0.000145208811077, detected: 8.93900536912e-05, displaced: 0.709088927083, unrecognised: 0.0726509611585, missing: 0.218025512894}
              32: {unobserved: 0.000522108389702, detected: 0.00048091972791, displaced: 0.99836576474, unrecognised: 6.01149659887e-05, missing: 0.000571092176893}
            unrecognised:
              1: {unobserved: 0.0139157809889, detected: 0.867939663395, displaced: 0.0308386301854, unrecognised: 0.0343532287247, missing: 0.0529526967062}
              2: {unobserved: 0.00956971848922, detected: 0.337162083673, displaced: 0.0215398319927, unrecognised: 0.5845552724, missing: 0.0471730934447}
              4: {unobserved: 0.0184563315491, detected: 0.182452817134, displaced: 0.000663772635518, unrecognised: 0.790627750214, missing: 0.00779932846733}
              8: {unobserved: 0.00574269543661, detected: 0.107985066835, displaced: 0.000619669066165, unrecognised: 0.878371457134, missing: 0.00728111152744}
              16: {unobserved: 0.00273493969179, detected: 0.0717771070363, displaced: 0.00147994035126, unrecognised: 0.906618713793, missing: 0.0173892991273}
              32: {unobserved: 0.00557927697125, detected: 0.400244025451, displaced: 0.00825245413302, unrecognised: 0.488957907381, missing: 0.096966336063}
            missing:
              1: {unobserved: 0.00393851550072, detected: 0.679867683621, displaced: 0.0369526117952, unrecognised: 0.00771099992781, missing: 0.271530189155}
              2: {unobserved: 0.00165389929169, detected: 0.333186118741, displaced: 0.00286760013905, unrecognised: 0.020849353648, missing: 0.64144302818}
              4: {unobserved: 0.00970493931601, detected: 0.291100165473, displaced: 0.00889375937576, unrecognised: 0.0356319057609, missing: 0.654669230075}
              8: {unobserved: 0.000631865461262, detected: 0.0278450781804, displaced: 0.00606393509565, unrecognised: 0.00148091559489, missing: 0.963978205668}
              16: {unobserved: 0.000554808697693, detected: 0.00437074292376, displaced: 0.000307489451923, unrecognised: 0.00129584840453, missing: 0.993471110522}
              32: {unobserved: 0.00473899095946, detected: 0.0459396808307, displaced: 0.00323193734487, unrecognised: 0.013620307382, missing: 0.932469083483}
          failure:
            unobserved:
              1: {unobserved: 0.998446087249, detected: 0.000388478187713, displaced: 0.000388478187713, unrecognised: 0.000388478187713, missing: 0.000388478187713}
              2: {unobserved: 0.9984731324, detected: 0.00038171689995, displaced: 0.00038171689995, unrecognised: 0.00038171689995, missing: 0.00038171689995}
              4: {unobserved: 0.986415569472, detected: 0.00339610763197, displaced: 0.00339610763197, unrecognised: 0.00339610763197, missing: 0.00339610763197}
              8: {unobserved: 0.983810079777, detected: 0.00404748005574, displaced: 0.00404748005574, unrecognised: 0.00404748005574, missing: 0.00404748005574}
              16: {unobserved: 0.988974312979, detected: 0.00275642175534, displaced: 0.00275642175534, unrecognised: 0.00275642175534, missing: 0.00275642175534}
              32: {unobserved: 0.999176177783, detected: 0.000205955554134, displaced: 0.000205955554134, unrecognised: 0.000205955554134, missing: 0.000205955554134}
            detected:
              1: {unobserved: 0.000256308717871, detected: 0.17249768166, displaced: 0.000276254193694, unrecognised: 0.742978343541, missing: 0.0839914118876}
              2: {unobserved: 0.00179181103619, detected: 0.392433072264, displaced: 0.000812751030032, unrecognised: 0.60333686361, missing: 0.00162550206006}
              4: {unobserved: 6.88449768515e-05, detected: 0.095145516438, displaced: 0.000653704620089, unrecognised: 0.902824524725, missing: 0.00130740924018}
              8: {unobserved: 0.000177360256422, detected: 0.301869917321, displaced: 0.00123245851774, unrecognised: 0.694255346869, missing: 0.00246491703549}
              16: {unobserved: 2.10602764571e-05, detected: 0.24106635154, displaced: 0.00892838339039, unrecognised: 0.732127438012, missing: 0.0178567667808}
              32: {unobserved: 5.13605905946e-05, detected: 0.241059047, displaced: 0.00892811285187, unrecognised: 0.732105253853, missing: 0.0178562257037}
            displaced:
              1: {unobserved: 0.00795276864183, detected: 0.103285123059, displaced: 0.00127512497604, unrecognised: 0.884936733371, missing: 0.00255024995208}
              2: {unobserved: 0.00206582657552, detected: 0.103898030909, displaced: 0.00128269173962, unrecognised: 0.890188067296, missing: 0.00256538347924}
              4: {unobserved: 0.0017493424783, detected: 0.103930981053, displaced: 0.00128309853152, unrecognised: 0.890470380874, missing: 0.00256619706304}
              8: {unobserved: 0.00175945684824, detected: 0.103929928015, displaced: 0.00128308553104, unrecognised: 0.890461358544, missing: 0.00256617106209}
              16: {unobserved: 0.000145208811077, detected: 0.104097992399, displaced: 0.00128516039999, unrecognised: 0.89190131759, missing: 0.00257032079997}
              32: {unobserved: 0.000522108389702, detected: 0.104058752211, displaced: 0.00128467595323, unrecognised: 0.891565111539, missing: 0.00256935190645}
            unrecognised:
              1: {unobserved: 0.0139157809889, detected: 0.0602082886364, displaced: 1.03745116935e-05, unrecognised: 0.925855181351, missing: 1.03745116935e-05}
              2: {unobserved: 0.00956971848922, detected: 0.0927675331544, displaced: 9.80870719037e-06, unrecognised: 0.897643130942, missing: 9.80870719037e-06}
              4: {unobserved: 0.0184563315491, detected: 0.0418709881885, displaced: 3.74275804949e-05, unrecognised: 0.939597825101, missing: 3.74275804949e-05}
              8: {unobserved: 0.00574269543661, detected: 0.146585763244, displaced: 3.71705557734e-05, unrecognised: 0.847597200208, missing: 3.71705557734e-05}
              16: {unobserved: 0.00273493969179, detected: 0.00296727501655, displaced: 5.93455003311e-05, unrecognised: 0.994179094291, missing: 5.93455003311e-05}
              32: {unobserved: 0.00557927697125, detected: 0.00533295757131, displaced: 0.000106659151426, unrecognised: 0.988874447155, missing: 0.000106659151426}
            missing:
              1: {unobserved: 0.00393851550072, detected: 0.13749405719, displaced: 0.13749405719, unrecognised: 0.583579312929, missing: 0.13749405719}
              2: {unobserved: 0.00165389929169, detected: 0.199669220142, displaced: 0.199669220142, unrecognised: 0.399338440283, missing: 0.199669220142}
              4: {unobserved: 0.00970493931601, detected: 0.198059012137, displaced: 0.198059012137, unrecognised: 0.396118024274, missing: 0.198059012137}
              8: {unobserved: 0.000631865461262, detected: 0.199873626908, displaced: 0.199873626908, unrecognised: 0.399747253815, missing: 0.199873626908}
              16: {unobserved: 0.000554808697693, detected: 0.19988903826, displaced: 0.19988903826, unrecognised: 0.399778076521, missing: 0.19988903826}
              32: {unobserved: 0.00473899095946, detected: 0.199052201808, displaced: 0.199052201808, unrecognised: 0.398104403616, missing: 0.199052201808}
        detection:
          success: {effect: 0.00357142857143, pose: 0.619642857143, held: 0.0294642857143, grip: 0.0116071428571, still: 0.198214285714, seen: 0.1375}
          failure: {effect: 0.0487804878049, pose: 0.00542005420054, held: 0.00542005420054, grip: 0.00542005420054, still: 0.0532971996387, seen: 0.881662149955}
      observe:
        onset: 0.000518948446569
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.403262159548, detected: 0.279991787799, displaced: 0.191406730789, unrecognised: 0.00172941029671, missing: 0.123609911567}
          failure: {unobserved: 0.403262159548, detected: 0.0573212661905, displaced: 2.9605349578e-06, unrecognised: 0.539407692657, missing: 5.9210699156e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.999832009432, detected: 1.77042702949e-06, displaced: 3.12428299321e-07, unrecognised: 1.31914170825e-06, missing: 0.000164588570623}
              2: {unobserved: 0.990434490942, detected: 0.00478258238721, displaced: 0.00478238958852, unrecognised: 1.74436913062e-07, missing: 3.62645161366e-07}
              4: {unobserved: 0.994686954464, detected: 0.00516764716768, displaced: 1.12149747378e-08, unrecognised: 0.000145288710313, missing: 9.84425560319e-08}
              8: {unobserved: 0.944108347446, detected: 0.0264196235568, displaced: 0.00775526331971, unrecognised: 1.6213270061e-08, missing: 0.0217167494638}
              16: {unobserved: 0.999783385324, detected: 3.1719390172e-06, displaced: 3.14367364641e-06, unrecognised: 3.76769748056e-05, missing: 0.000172622088785}
              32: {unobserved: 0.999979557761, detected: 2.78200584531e-08, displaced: 2.54812025411e-06, unrecognised: 2.07286710042e-08, missing: 1.78455696403e-05}
            detected:
              1: {unobserved: 0.00945343447023, detected: 0.965931694611, displaced: 0.000375509192304, unrecognised: 0.0186182564457, missing: 0.00562110528068}
              2: {unobserved: 0.000521434873033, detected: 0.973313613968, displaced: 0.0241714383444, unrecognised: 0.000631488173637, missing: 0.0013620246408}
              4: {unobserved: 0.00488592424916, detected: 0.971292108191, displaced: 0.0187692446641, unrecognised: 0.00489543696968, missing: 0.000157285926076}
              8: {unobserved: 0.000963691566684, detected: 0.990010215741, displaced: 0.00590659249521, unrecognised: 0.00308984977438, missing: 2.96504226388e-05}
              16: {unobserved: 0.000150744878607, detected: 0.995456703767, displaced: 4.24767494671e-06, unrecognised: 0.00438820878036, missing: 9.48989455307e-08}
              32: {unobserved: 0.00147958009059, detected: 0.998202606665, displaced: 2.98617960344e-07, unrecognised: 0.000316501921569, missing: 1.01270438725e-06}
            displaced:
              1: {unobserved: 0.0232536644355, detected: 0.0875516812278, displaced: 0.845863939325, unrecognised: 9.30284385155e-06, missing: 0.0433214121678}
              2: {unobserved: 0.00096084957001, detected: 0.0261853245593, displaced: 0.947146925835, unrecognised: 4.50508015384e-06, missing: 0.025702394956}
              4: {unobserved: 0.00043099742219, detected: 1.56278893803e-05, displaced: 0.968614564231, unrecognised: 1.95348617254e-06, missing: 0.0309368569716}
              8: {unobserved: 0.000358407876493, detected: 0.0144913572943, displaced: 0.970477326284, unrecognised: 8.25633220967e-07, missing: 0.0146720829124}
              16: {unobserved: 1.01061077306e-05, detected: 4.66982449673e-06, displaced: 0.99972529773, unrecognised: 6.40330262478e-05, missing: 0.000195893311147}
              32: {unobserved: 3.30448347912e-05, detected: 1.57160797874e-05, displaced: 0.999930611731, unrecognised: 1.96450997342e-06, missing: 1.86628447475e-05}
            unrecognised:
              1: {unobserved: 0.0112396692602, detected: 0.655120990123, displaced: 0.00156738831498, unrecognised: 0.182533933213, missing: 0.149538019088}
              2: {unobserved: 0.00361522698482, detected: 0.523905612819, displaced: 0.124608681497, unrecognised: 0.321893923766, missing: 0.0259765549334}
              4: {unobserved: 0.00277837249126, detected: 0.18536709175, displaced: 0.000674374914905, unrecognised: 0.803256255594, missing: 0.00792390525013}
              8: {unobserved: 0.00057872124555, detected: 0.364446326263, displaced: 0.000443965543654, unrecognised: 0.62931439181, missing: 0.00521659513793}
              16: {unobserved: 0.000208774022274, detected: 0.0719589251615, displaced: 0.00148368917859, unrecognised: 0.908915263789, missing: 0.0174333478484}
              32: {unobserved: 0.000743903596167, detected: 0.402190213075, displaced: 0.00829258171289, unrecognised: 0.491335466489, missing: 0.0974378351265}
            missing:
              1: {unobserved: 0.0056392381033, detected: 0.0721551792373, displaced: 0.105125373407, unrecognised: 0.0368398137681, missing: 0.780240395485}
              2: {unobserved: 0.000671896587251, detected: 0.0169663771109, displaced: 0.0349088795342, unrecognised: 0.0243672948489, missing: 0.923085551919}
              4: {unobserved: 0.000997704041833, detected: 0.007330120998, displaced: 0.0103226092153, unrecognised: 0.00209671052406, missing: 0.979252855221}
              8: {unobserved: 3.73884888321e-05, detected: 0.000848919923725, displaced: 0.00628232317864, unrecognised: 4.51490473725e-05, missing: 0.992786219361}
              16: {unobserved: 2.70638389119e-05, detected: 0.000109267131426, displaced: 7.68713487417e-06, unrecognised: 3.2395782684e-05, missing: 0.999823586112}
              32: {unobserved: 0.00197457956644, detected: 0.0120805839615, displaced: 0.000849890328952, unrecognised: 0.00358168067201, missing: 0.981513265471}
          failure:
            unobserved:
              1: {unobserved: 0.999832009432, detected: 4.19976419149e-05, displaced: 4.19976419149e-05, unrecognised: 4.19976419149e-05, missing: 4.19976419149e-05}
              2: {unobserved: 0.990434490942, detected: 0.00239137726445, displaced: 0.00239137726445, unrecognised: 0.00239137726445, missing: 0.00239137726445}
              4: {unobserved: 0.994686954464, detected: 0.00132826138388, displaced: 0.00132826138388, unrecognised: 0.00132826138388, missing: 0.00132826138388}
              8: {unobserved: 0.944108347446, detected: 0.0139729131384, displaced: 0.0139729131384, unrecognised: 0.0139729131384, missing: 0.0139729131384}
              16: {unobserved: 0.999783385324, detected: 5.41536690636e-05, displaced: 5.41536690636e-05, unrecognised: 5.41536690636e-05, missing: 5.41536690636e-05}
              32: {unobserved: 0.999979557761, detected: 5.11055965594e-06, displaced: 5.11055965594e-06, unrecognised: 5.11055965594e-06, missing: 5.11055965594e-06}
            detected:
              1: {unobserved: 0.00945343447023, detected: 0.258108625065, displaced: 7.55240594798e-05, unrecognised: 0.730495346491, missing: 0.00186706991488}
              2: {unobserved: 0.000521434873033, detected: 0.29113304128, displaced: 0.000384629289778, unrecognised: 0.707191635978, missing: 0.000769258579555}
              4: {unobserved: 0.00488592424916, detected: 0.104046203637, displaced: 0.00209257869514, unrecognised: 0.884790136028, missing: 0.00418515739027}
              8: {unobserved: 0.000963691566684, detected: 0.262678103621, displaced: 0.00276025090933, unrecognised: 0.728077452084, missing: 0.00552050181867}
              16: {unobserved: 0.000150744878607, detected: 0.241035088288, displaced: 0.00892722549216, unrecognised: 0.732032490357, missing: 0.0178544509843}
              32: {unobserved: 0.00147958009059, detected: 0.240714744085, displaced: 0.00891536089205, unrecognised: 0.731059593148, missing: 0.0178307217841}
            displaced:
              1: {unobserved: 0.0232536644355, detected: 0.101692099204, displaced: 0.00125545801486, unrecognised: 0.871287862316, missing: 0.00251091602973}
              2: {unobserved: 0.00096084957001, detected: 0.104013073502, displaced: 0.00128411201855, unrecognised: 0.891173740872, missing: 0.0025682240371}
              4: {unobserved: 0.00043099742219, detected: 0.104068238058, displaced: 0.00128479306244, unrecognised: 0.891646385333, missing: 0.00256958612488}
              8: {unobserved: 0.000358407876493, detected: 0.104075795581, displaced: 0.0012848863652, unrecognised: 0.891711137447, missing: 0.00256977273039}
              16: {unobserved: 1.01061077306e-05, detected: 0.104112058362, displaced: 0.00128533405385, unrecognised: 0.892021833369, missing: 0.00257066810769}
              32: {unobserved: 3.30448347912e-05, detected: 0.104109670139, displaced: 0.00128530456962, unrecognised: 0.892001371317, missing: 0.00257060913924}
            unrecognised:
              1: {unobserved: 0.0112396692602, detected: 0.238360852453, displaced: 4.69054718655e-06, unrecognised: 0.750390097193, missing: 4.69054718655e-06}
              2: {unobserved: 0.00361522698482, detected: 0.193527603113, displaced: 3.52012334436e-06, unrecognised: 0.802850129655, missing: 3.52012334436e-06}
              4: {unobserved: 0.00277837249126, detected: 0.0723868623653, displaced: 3.83877160184e-06, unrecognised: 0.9248270876, missing: 3.83877160184e-06}
              8: {unobserved: 0.00057872124555, detected: 0.0260089353151, displaced: 2.43938740259e-06, unrecognised: 0.973407464665, missing: 2.43938740259e-06}
              16: {unobserved: 0.000208774022274, detected: 0.000117737203602, displaced: 2.35474407203e-06, unrecognised: 0.999668779286, missing: 2.35474407203e-06}
              32: {unobserved: 0.000743903596167, detected: 0.00038079392284, displaced: 7.61587845679e-06, unrecognised: 0.998860070724, missing: 7.61587845679e-06}
            missing:
              1: {unobserved: 0.0056392381033, detected: 0.165409636529, displaced: 0.165409636529, unrecognised: 0.498131852309, missing: 0.165409636529}
              2: {unobserved: 0.000671896587251, detected: 0.199865620683, displaced: 0.199865620683, unrecognised: 0.399731241365, missing: 0.199865620683}
              4: {unobserved: 0.000997704041833, detected: 0.199800459192, displaced: 0.199800459192, unrecognised: 0.399600918383, missing: 0.199800459192}
              8: {unobserved: 3.73884888321e-05, detected: 0.199992522302, displaced: 0.199992522302, unrecognised: 0.399985044604, missing: 0.199992522302}
              16: {unobserved: 2.70638389119e-05, detected: 0.199994587232, displaced: 0.199994587232, unrecognised: 0.399989174464, missing: 0.199994587232}
              32: {unobserved: 0.00197457956644, detected: 0.199605084087, displaced: 0.199605084087, unrecognised: 0.399210168173, missing: 0.199605084087}
      pick-up:
        onset: 0.0701174303477
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.746695854595, detected: 0.242039202421, displaced: 0.00450593694306, unrecognised: 0.00458070783226, missing: 0.00217829820906}
          failure: {unobserved: 0.746695854595, detected: 0.0395884111113, displaced: 9.72657245394e-06, unrecognised: 0.213686554577, missing: 1.94531449079e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.995390737769, detected: 4.4871651748e-07, displaced: 7.91852677906e-08, unrecognised: 3.34337797338e-07, missing: 0.00460839999123}
              2: {unobserved: 0.999957090372, detected: 2.12854602741e-05, displaced: 2.10957840465e-05, unrecognised: 1.7161182498e-07, missing: 3.56771951932e-07}
              4: {unobserved: 0.999838472883, detected: 2.69459842712e-05, displaced: 1.03806117259e-08, unrecognised: 0.000134479633273, missing: 9.11187029273e-08}
              8: {unobserved: 0.999901998062, detected: 6.68669335462e-05, displaced: 7.77624846202e-06, unrecognised: 1.26713118054e-08, missing: 2.33460850759e-05}
              16: {unobserved: 0.999963932983, detected: 5.28137703549e-07, displaced: 5.23431431475e-07, unrecognised: 6.27333339091e-06, missing: 2.87421142268e-05}
              32: {unobserved: 0.997487217376, detected: 1.75984519203e-09, displaced: 0.000314097375078, unrecognised: 1.31125720191e-09, missing: 0.00219868217766}
            detected:
              1: {unobserved: 0.0242515735621, detected: 0.968809092005, displaced: 0.000105862178865, unrecognised: 0.00524879080034, missing: 0.00158468145345}
              2: {unobserved: 0.0242874706617, detected: 0.966131007528, displaced: 0.0022927817115, unrecognised: 0.00690674205111, missing: 0.00038199804786}
              4: {unobserved: 0.00129976219446, detected: 0.988759244727, displaced: 0.00493942750381, unrecognised: 0.00496017326306, missing: 4.13923118979e-05}
              8: {unobserved: 0.115049848211, detected: 0.851884126247, displaced: 0.000956844581013, unrecognised: 0.0283292207925, missing: 0.00377996016825}
              16: {unobserved: 0.040924247528, detected: 0.92861225474, displaced: 4.27727345961e-06, unrecognised: 0.0304591248986, missing: 9.55602173318e-08}
              32: {unobserved: 0.0115407247066, detected: 0.983815999629, displaced: 4.3628311114e-06, unrecognised: 0.00462411714502, missing: 1.47956881169e-05}
            displaced:
              1: {unobserved: 0.0723447337994, detected: 0.0366601316786, displaced: 0.796153184831, unrecognised: 3.7170480312e-05, missing: 0.0948047792108}
              2: {unobserved: 0.054131653151, detected: 0.00826481592385, displaced: 0.931965839142, unrecognised: 2.47382904803e-05, missing: 0.0056129534929}
              4: {unobserved: 0.0407491401639, detected: 9.98597611181e-05, displaced: 0.953592722247, unrecognised: 1.24824701398e-05, missing: 0.0055457953578}
              8: {unobserved: 0.0989245762534, detected: 0.00375702992844, displaced: 0.891088539696, unrecognised: 1.12455617366e-05, missing: 0.00621860856075}
              16: {unobserved: 0.000145208811077, detected: 8.93900536912e-05, displaced: 0.99478987598, unrecognised: 0.00122572393423, missing: 0.00374980122132}
              32: {unobserved: 0.000522108389702, detected: 0.00048091972791, displaced: 0.99836576474, unrecognised: 6.01149659887e-05, missing: 0.000571092176893}
            unrecognised:
              1: {unobserved: 0.327553091168, detected: 0.546715483367, displaced: 0.000390484464219, unrecognised: 0.10939225805, missing: 0.0159486829506}
              2: {unobserved: 0.147926956351, detected: 0.386341483791, displaced: 0.0153562956015, unrecognised: 0.416744362789, missing: 0.0336309014675}
              4: {unobserved: 0.141946288056, detected: 0.159498066188, displaced: 0.000580262083185, unrecognised: 0.691157304195, missing: 0.00681807947743}
              8: {unobserved: 0.0976959127887, detected: 0.0979981406383, displaced: 0.000562359389821, unrecognised: 0.797135864353, missing: 0.00660772283039}
              16: {unobserved: 0.00273493969179, detected: 0.0717771070363, displaced: 0.00147994035126, unrecognised: 0.906618713793, missing: 0.0173892991273}
              32: {unobserved: 0.00557927697125, detected: 0.400244025451, displaced: 0.00825245413302, unrecognised: 0.488957907381, missing: 0.096966336063}
            missing:
              1: {unobserved: 0.374914839843, detected: 0.128243974164, displaced: 0.00774846161703, unrecognised: 0.0310083104736, missing: 0.458084413902}
              2: {unobserved: 0.0613530224461, detected: 0.0856118811489, displaced: 0.00515194468833, unrecognised: 0.0374580525783, missing: 0.810425099138}
              4: {unobserved: 0.12392672544, detected: 0.0658843525635, displaced: 0.0927813367748, unrecognised: 0.0188455845993, missing: 0.698562000623}
              8: {unobserved: 0.000631865461262, detected: 0.0278450781804, displaced: 0.00606393509565, unrecognised: 0.00148091559489, missing: 0.963978205668}
              16: {unobserved: 0.000554808697693, detected: 0.00437074292376, displaced: 0.000307489451923, unrecognised: 0.00129584840453, missing: 0.993471110522}
              32: {unobserved: 0.00473899095946, detected: 0.0459396808307, displaced: 0.00323193734487, unrecognised: 0.013620307382, missing: 0.932469083483}
          failure:
            unobserved:
              1: {unobserved: 0.995390737769, detected: 0.0011523155577, displaced: 0.0011523155577, unrecognised: 0.0011523155577, missing: 0.0011523155577}
              2: {unobserved: 0.999957090372, detected: 1.07274070244e-05, displaced: 1.07274070244e-05, unrecognised: 1.07274070244e-05, missing: 1.07274070244e-05}
              4: {unobserved: 0.999838472883, detected: 4.03817792148e-05, displaced: 4.03817792148e-05, unrecognised: 4.03817792148e-05, missing: 4.03817792148e-05}
              8: {unobserved: 0.999901998062, detected: 2.45004845989e-05, displaced: 2.45004845989e-05, unrecognised: 2.45004845989e-05, missing: 2.45004845989e-05}
              16: {unobserved: 0.999963932983, detected: 9.01675418821e-06, displaced: 9.01675418821e-06, unrecognised: 9.01675418821e-06, missing: 9.01675418821e-06}
              32: {unobserved: 0.997487217376, detected: 0.000628195655961, displaced: 0.000628195655961, unrecognised: 0.000628195655961, missing: 0.000628195655961}
            detected:
              1: {unobserved: 0.0242515735621, detected: 0.288146850386, displaced: 0.00031884114986, unrecognised: 0.679400495486, missing: 0.00788223941654}
              2: {unobserved: 0.0242874706617, detected: 0.345085711596, displaced: 0.000714691975197, unrecognised: 0.628482741817, missing: 0.00142938395039}
              4: {unobserved: 0.00129976219446, detected: 0.0520143086971, displaced: 0.00104611250019, unrecognised: 0.943547591608, missing: 0.00209222500037}
              8: {unobserved: 0.115049848211, detected: 0.204363536246, displaced: 0.00120179310782, unrecognised: 0.67698123622, missing: 0.00240358621563}
              16: {unobserved: 0.040924247528, detected: 0.231205761757, displaced: 0.00856317636136, unrecognised: 0.702180461631, missing: 0.0171263527227}
              32: {unobserved: 0.0115407247066, detected: 0.23828928958, displaced: 0.00882552924369, unrecognised: 0.723693397983, missing: 0.0176510584874}
            displaced:
              1: {unobserved: 0.0723447337994, detected: 0.0965810752728, displaced: 0.00119235895399, unrecognised: 0.827497114066, missing: 0.00238471790797}
              2: {unobserved: 0.054131653151, detected: 0.0984772957516, displaced: 0.00121576908335, unrecognised: 0.843743743847, missing: 0.00243153816671}
              4: {unobserved: 0.0407491401639, detected: 0.0998705908056, displaced: 0.00123297025686, unrecognised: 0.85568135826, missing: 0.00246594051372}
              8: {unobserved: 0.0989245762534, detected: 0.0938137651973, displaced: 0.00115819463206, unrecognised: 0.803787074653, missing: 0.00231638926413}
              16: {unobserved: 0.000145208811077, detected: 0.104097992399, displaced: 0.00128516039999, unrecognised: 0.89190131759, missing: 0.00257032079997}
              32: {unobserved: 0.000522108389702, detected: 0.104058752211, displaced: 0.00128467595323, unrecognised: 0.891565111539, missing: 0.00256935190645}
            unrecognised:
              1: {unobserved: 0.327553091168, detected: 0.11866637131, displaced: 9.69970040572e-06, unrecognised: 0.553761138121, missing: 9.69970040572e-06}
              2: {unobserved: 0.147926956351, detected: 0.0583552859131, displaced: 9.79749076636e-06, unrecognised: 0.793698162754, missing: 9.79749076636e-06}
              4: {unobserved: 0.141946288056, detected: 0.0977828352817, displaced: 1.39065836618e-05, unrecognised: 0.760243063495, missing: 1.39065836618e-05}
              8: {unobserved: 0.0976959127887, detected: 0.0316283809466, displaced: 5.4124815332e-05, unrecognised: 0.870567456634, missing: 5.4124815332e-05}
              16: {unobserved: 0.00273493969179, detected: 0.00296727501655, displaced: 5.93455003311e-05, unrecognised: 0.994179094291, missing: 5.93455003311e-05}
              32: {unobserved: 0.00557927697125, detected: 0.00533295757131, displaced: 0.000106659151426, unrecognised: 0.988874447155, missing: 0.000106659151426}
            missing:
              1: {unobserved: 0.374914839843, detected: 0.103981485496, displaced: 0.103981485496, unrecognised: 0.313140703668, missing: 0.103981485496}
              2: {unobserved: 0.0613530224461, detected: 0.187729395511, displaced: 0.187729395511, unrecognised: 0.375458791022, missing: 0.187729395511}
              4: {unobserved: 0.12392672544, detected: 0.175214654912, displaced: 0.175214654912, unrecognised: 0.350429309824, missing: 0.175214654912}
              8: {unobserved: 0.000631865461262, detected: 0.199873626908, displaced: 0.199873626908, unrecognised: 0.399747253815, missing: 0.199873626908}
              16: {unobserved: 0.000554808697693, detected: 0.19988903826, displaced: 0.19988903826, unrecognised: 0.399778076521, missing: 0.19988903826}
              32: {unobserved: 0.00473899095946, detected: 0.199052201808, displaced: 0.199052201808, unrecognised: 0.398104403616, missing: 0.199052201808}
        detection:
          success: {effect: 0.0260869565217, pose: 0.0369565217391, held: 0.644565217391, grip: 0.144565217391, still: 0.132608695652, seen: 0.0152173913043}
          failure: {effect: 0.131707317073, pose: 0.0146341463415, held: 0.0146341463415, grip: 0.0146341463415, still: 0.143902439024, seen: 0.680487804878}
      put-down:
        onset: 0.0019801980198
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.998504562222, detected: 0.00128821137272, displaced: 8.25701840754e-05, unrecognised: 3.87366295662e-05, missing: 8.59195918951e-05}
          failure: {unobserved: 0.998504562222, detected: 0.000155694678713, displaced: 1.92215652732e-06, unrecognised: 0.00133397662996, missing: 3.84431305464e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.999672860474, detected: 3.447673689e-06, displaced: 6.08413003941e-07, unrecognised: 2.56885490553e-06, missing: 0.000320514584897}
              2: {unobserved: 0.999823822969, detected: 8.7393187856e-05, displaced: 8.66144210369e-05, unrecognised: 7.04598550637e-07, missing: 1.46482330264e-06}
              4: {unobserved: 0.99931391765, detected: 0.000114452387738, displaced: 4.40913861691e-08, unrecognised: 0.000571198846378, missing: 3.87024389706e-07}
              8: {unobserved: 0.999580572015, detected: 0.000286176617145, displaced: 3.32807317596e-05, unrecognised: 5.42305883486e-08, missing: 9.99164055577e-05}
              16: {unobserved: 0.999855305945, detected: 2.1187886611e-06, displaced: 2.09990798691e-06, unrecognised: 2.51674280526e-05, missing: 0.000115307930698}
              32: {unobserved: 0.999994933443, detected: 6.89513133852e-09, displaced: 6.31545179825e-07, unrecognised: 5.13754884047e-09, missing: 4.42297943723e-06}
            detected:
              1: {unobserved: 0.00871449640762, detected: 0.858514914529, displaced: 0.0050765415563, unrecognised: 0.0517018344411, missing: 0.0759922130658}
              2: {unobserved: 0.00750866217167, detected: 0.938222864238, displaced: 0.00441962891729, unrecognised: 0.0157906965294, missing: 0.0340581481434}
              4: {unobserved: 0.00749033348144, detected: 0.968102714672, displaced: 0.00712664335999, unrecognised: 0.0105166020175, missing: 0.00676370646948}
              8: {unobserved: 0.0333437282073, detected: 0.950784203045, displaced: 0.00302104834418, unrecognised: 0.0108279005717, missing: 0.00202311983185}
              16: {unobserved: 0.00706993480665, detected: 0.985270902039, displaced: 0.000394213629956, unrecognised: 0.00725614224507, missing: 8.80727886807e-06}
              32: {unobserved: 0.0115407247066, detected: 0.983815999629, displaced: 4.3628311114e-06, unrecognised: 0.00462411714502, missing: 1.47956881169e-05}
            displaced:
              1: {unobserved: 0.0302205208389, detected: 0.0936516299972, displaced: 0.833845490263, unrecognised: 9.49553618499e-05, missing: 0.0421874035387}
              2: {unobserved: 0.00826330630208, detected: 0.0243936589676, displaced: 0.950703350072, unrecognised: 7.30152282856e-05, missing: 0.0165666694296}
              4: {unobserved: 0.00594776442622, detected: 0.000415788110115, displaced: 0.970493333484, unrecognised: 5.19735137644e-05, missing: 0.0230911404663}
              8: {unobserved: 0.00774161013224, detected: 0.0116423088037, displaced: 0.961310968548, unrecognised: 3.48478199275e-05, missing: 0.0192702646964}
              16: {unobserved: 0.000275896741046, detected: 0.000250303834233, displaced: 0.985541678654, unrecognised: 0.00343218722643, missing: 0.0104999335446}
              32: {unobserved: 0.000522108389702, detected: 0.00048091972791, displaced: 0.99836576474, unrecognised: 6.01149659887e-05, missing: 0.000571092176893}
            unrecognised:
              1: {unobserved: 0.0876694202298, detected: 0.532076330144, displaced: 0.00366551915407, unrecognised: 0.22687674909, missing: 0.149711981383}
              2: {unobserved: 0.0325370428633, detected: 0.32934355158, displaced: 0.0210403396835, unrecognised: 0.57099988056, missing: 0.0460791853129}
              4: {unobserved: 0.0258388641687, detected: 0.181080525797, displaced: 0.000658780169781, unrecognised: 0.78468116287, missing: 0.00774066699493}
              8: {unobserved: 0.0074655040676, detected: 0.107797954702, displaced: 0.000618595328803, unrecognised: 0.876849450788, missing: 0.00726849511343}
              16: {unobserved: 0.00273493969179, detected: 0.0717771070363, displaced: 0.00147994035126, unrecognised: 0.906618713793, missing: 0.0173892991273}
              32: {unobserved: 0.00557927697125, detected: 0.400244025451, displaced: 0.00825245413302, unrecognised: 0.488957907381, missing: 0.096966336063}
            missing:
              1: {unobserved: 0.0248126476545, detected: 0.364201704763, displaced: 0.0220049553876, unrecognised: 0.0880608980648, missing: 0.50091979413}
              2: {unobserved: 0.00430013815841, detected: 0.200264849412, displaced: 0.0120515215101, unrecognised: 0.0876225490923, missing: 0.695760941827}
              4: {unobserved: 0.0106754332476, detected: 0.149605478132, displaced: 0.010681227178, unrecognised: 0.0427932063524, missing: 0.78624465509}
              8: {unobserved: 0.000631865461262, detected: 0.0278450781804, displaced: 0.00606393509565, unrecognised: 0.00148091559489, missing: 0.963978205668}
              16: {unobserved: 0.000554808697693, detected: 0.00437074292376, displaced: 0.000307489451923, unrecognised: 0.00129584840453, missing: 0.993471110522}
              32: {unobserved: 0.00473899095946, detected: 0.0459396808307, displaced: 0.00323193734487, unrecognised: 0.013620307382, missing: 0.932469083483}
          failure:
            unobserved:
              1: {unobserved: 0.999672860474, detected: 8.17848816238e-05, displaced: 8.17848816238e-05, unrecognised: 8.17848816238e-05, missing: 8.17848816238e-05}
              2: {unobserved: 0.999823822969, detected: 4.40442576866e-05, displaced: 4.40442576866e-05, unrecognised: 4.40442576866e-05, missing: 4.40442576866e-05}
              4: {unobserved: 0.99931391765, detected: 0.000171520587473, displaced: 0.000171520587473, unrecognised: 0.000171520587473, missing: 0.000171520587473}
              8: {unobserved: 0.999580572015, detected: 0.000104856996263, displaced: 0.000104856996263, unrecognised: 0.000104856996263, missing: 0.000104856996263}
              16: {unobserved: 0.999855305945, detected: 3.61735138496e-05, displaced: 3.61735138496e-05, unrecognised: 3.61735138496e-05, missing: 3.61735138496e-05}
              32: {unobserved: 0.999994933443, detected: 1.26663932431e-06, displaced: 1.26663932431e-06, unrecognised: 1.26663932431e-06, missing: 1.26663932431e-06}
            detected:
              1: {unobserved: 0.00871449640762, detected: 0.247105338884, displaced: 0.000716037013955, unrecognised: 0.725762600844, missing: 0.0177015268499}
              2: {unobserved: 0.00750866217167, detected: 0.304695564, displaced: 0.00145946426532, unrecognised: 0.683417381033, missing: 0.00291892853064}
              4: {unobserved: 0.00749033348144, detected: 0.103773894261, displaced: 0.00208710200517, unrecognised: 0.882474466242, missing: 0.00417420401034}
              8: {unobserved: 0.0333437282073, detected: 0.254164372391, displaced: 0.00267078766878, unrecognised: 0.704479536396, missing: 0.00534157533756}
              16: {unobserved: 0.00706993480665, detected: 0.239367069288, displaced: 0.00886544701065, unrecognised: 0.726966654874, missing: 0.0177308940213}
              32: {unobserved: 0.0115407247066, detected: 0.23828928958, displaced: 0.00882552924369, unrecognised: 0.723693397983, missing: 0.0176510584874}
            displaced:
              1: {unobserved: 0.0302205208389, detected: 0.100966758113, displaced: 0.00124650318658, unrecognised: 0.865073211488, missing: 0.00249300637316}
              2: {unobserved: 0.00826330630208, detected: 0.103252792017, displaced: 0.00127472582738, unrecognised: 0.884659724198, missing: 0.00254945165475}
              4: {unobserved: 0.00594776442622, detected: 0.103493870285, displaced: 0.00127770210228, unrecognised: 0.886725258982, missing: 0.00255540420456}
              8: {unobserved: 0.00774161013224, detected: 0.103307107428, displaced: 0.001275396388, unrecognised: 0.885125093275, missing: 0.00255079277601}
              16: {unobserved: 0.000275896741046, detected: 0.104084386072, displaced: 0.00128499242064, unrecognised: 0.891784739925, missing: 0.00256998484128}
              32: {unobserved: 0.000522108389702, detected: 0.104058752211, displaced: 0.00128467595323, unrecognised: 0.891565111539, missing: 0.00256935190645}
            unrecognised:
              1: {unobserved: 0.0876694202298, detected: 0.160994831068, displaced: 6.22031481219e-05, unrecognised: 0.751211342406, missing: 6.22031481219e-05}
              2: {unobserved: 0.0325370428633, detected: 0.140202900781, displaced: 5.71179581581e-05, unrecognised: 0.82714582044, missing: 5.71179581581e-05}
              4: {unobserved: 0.0258388641687, detected: 0.0756827050599, displaced: 6.76511507908e-05, unrecognised: 0.89834312847, missing: 6.76511507908e-05}
              8: {unobserved: 0.0074655040676, detected: 0.0347912190412, displaced: 5.95372968652e-05, unrecognised: 0.957624202297, missing: 5.95372968652e-05}
              16: {unobserved: 0.00273493969179, detected: 0.00296727501655, displaced: 5.93455003311e-05, unrecognised: 0.994179094291, missing: 5.93455003311e-05}
              32: {unobserved: 0.00557927697125, detected: 0.00533295757131, displaced: 0.000106659151426, unrecognised: 0.988874447155, missing: 0.000106659151426}
            missing:
              1: {unobserved: 0.0248126476545, detected: 0.162220183741, displaced: 0.162220183741, unrecognised: 0.488526801123, missing: 0.162220183741}
              2: {unobserved: 0.00430013815841, detected: 0.199139972368, displaced: 0.199139972368, unrecognised: 0.398279944737, missing: 0.199139972368}
              4: {unobserved: 0.0106754332476, detected: 0.19786491335, displaced: 0.19786491335, unrecognised: 0.395729826701, missing: 0.19786491335}
              8: {unobserved: 0.000631865461262, detected: 0.199873626908, displaced: 0.199873626908, unrecognised: 0.399747253815, missing: 0.199873626908}
              16: {unobserved: 0.000554808697693, detected: 0.19988903826, displaced: 0.19988903826, unrecognised: 0.399778076521, missing: 0.19988903826}
              32: {unobserved: 0.00473899095946, detected: 0.199052201808, displaced: 0.199052201808, unrecognised: 0.398104403616, missing: 0.199052201808}
        detection:
          success: {effect: 0.0333333333333, pose: 0.283333333333, held: 0.275, grip: 0.108333333333, still: 0.183333333333, seen: 0.116666666667}
          failure: {effect: 0.609756097561, pose: 0.0121951219512, held: 0.0121951219512, grip: 0.0121951219512, still: 0.0365853658537, seen: 0.317073170732}
      stack:
        onset: 0.0272145798651
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.664638666458, detected: 0.265246291728, displaced: 0.00280433291316, unrecognised: 0.0313951504564, missing: 0.0359155584443}
          failure: {unobserved: 0.664638666458, detected: 0.00979752310369, displaced: 0.000120957075354, unrecognised: 0.325200939212, missing: 0.000241914150708}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.999913671514, detected: 9.09802779044e-07, displaced: 1.60553431596e-07, unrecognised: 6.77892266738e-07, missing: 8.45802376813e-05}
              2: {unobserved: 0.999956271095, detected: 2.16918652436e-05, displaced: 2.14985675128e-05, unrecognised: 1.7488842307e-07, missing: 3.6358382691e-07}
              4: {unobserved: 0.964961588661, detected: 0.0037591755527, displaced: 5.44907882933e-09, unrecognised: 0.0312791825065, missing: 4.78308030574e-08}
              8: {unobserved: 0.978112893471, detected: 0.0210581109128, displaced: 5.19128220749e-06, unrecognised: 8.45913757032e-09, missing: 0.000823795874694}
              16: {unobserved: 0.964865146482, detected: 0.000509204996406, displaced: 0.000509201336375, unrecognised: 0.00611040993645, missing: 0.0280060372489}
              32: {unobserved: 0.999998215676, detected: 2.42830486362e-09, displaced: 2.22415521397e-07, unrecognised: 1.8093251925e-09, missing: 1.55767047092e-06}
            detected:
              1: {unobserved: 0.00559556290637, detected: 0.696417535491, displaced: 0.00822079833091, unrecognised: 0.133848940481, missing: 0.155917162791}
              2: {unobserved: 0.000167979019501, detected: 0.840137626178, displaced: 5.02189044221e-05, unrecognised: 0.0479027524742, missing: 0.111741423424}
              4: {unobserved: 0.0309501769432, detected: 0.903194890053, displaced: 0.00178903242021, unrecognised: 0.0329128963236, missing: 0.0311530042598}
              8: {unobserved: 0.0142530169408, detected: 0.970361051856, displaced: 2.09766812092e-05, unrecognised: 0.00979609848627, missing: 0.0055688560362}
              16: {unobserved: 0.0200831757036, detected: 0.964485675847, displaced: 0.00236938271539, unrecognised: 0.0130617136158, missing: 5.2118171565e-08}
              32: {unobserved: 0.0474532530366, detected: 0.942988899197, displaced: 2.96867370655e-08, unrecognised: 0.00955771740342, missing: 1.00676760483e-07}
            displaced:
              1: {unobserved: 0.0651102604195, detected: 0.369142632203, displaced: 0.551475450085, unrecognised: 3.20504914487e-05, missing: 0.0142396068007}
              2: {unobserved: 0.00550887086806, detected: 0.012179962104, displaced: 0.974002830471, unrecognised: 3.64571266129e-05, missing: 0.0082718794302}
              4: {unobserved: 0.00424840316159, detected: 0.00023077459306, displaced: 0.982675715373, unrecognised: 2.88468241325e-05, missing: 0.0128162600487}
              8: {unobserved: 0.00430089451791, detected: 0.00447186766061, displaced: 0.983812049838, unrecognised: 1.33852177952e-05, missing: 0.00740180276613}
              16: {unobserved: 0.000153275967248, detected: 9.62661646891e-05, displaced: 0.994392202623, unrecognised: 0.00132000974654, missing: 0.00403824549843}
              32: {unobserved: 0.000522108389702, detected: 0.00048091972791, displaced: 0.99836576474, unrecognised: 6.01149659887e-05, missing: 0.000571092176893}
            unrecognised:
              1: {unobserved: 0.0508256738425, detected: 0.471591104259, displaced: 8.85019183999e-05, unrecognised: 0.280724463314, missing: 0.196770256666}
              2: {unobserved: 0.0237282696799, detected: 0.303821756075, displaced: 0.0121455401603, unrecognised: 0.613814780935, missing: 0.04648965315}
              4: {unobserved: 0.00403732252636, detected: 0.167577311199, displaced: 5.57254528958e-05, unrecognised: 0.82767486675, missing: 0.000654774071525}
              8: {unobserved: 0.00111425433845, detected: 0.0570512261227, displaced: 4.98611528156e-05, unrecognised: 0.94119878984, missing: 0.000585868545583}
              16: {unobserved: 0.000854668653684, detected: 0.0132874262412, displaced: 0.000273967551364, unrecognised: 0.982364818825, missing: 0.00321911872853}
              32: {unobserved: 0.00557927697125, detected: 0.400244025451, displaced: 0.00825245413302, unrecognised: 0.488957907381, missing: 0.096966336063}
            missing:
              1: {unobserved: 0.00108827401993, detected: 0.357751233949, displaced: 0.00497504029337, unrecognised: 0.122985201176, missing: 0.513200250562}
              2: {unobserved: 0.000236271327385, detected: 0.254215579294, displaced: 0.00598946823041, unrecognised: 0.121105375047, missing: 0.618453306101}
              4: {unobserved: 0.00114789604813, detected: 0.315147695803, displaced: 0.000606559177358, unrecognised: 0.0932899637104, missing: 0.589807885262}
              8: {unobserved: 0.000300888314887, detected: 0.258674824049, displaced: 0.00189478368025, unrecognised: 0.000462738247815, missing: 0.738666765708}
              16: {unobserved: 0.000554808697693, detected: 0.00437074292376, displaced: 0.000307489451923, unrecognised: 0.00129584840453, missing: 0.993471110522}
              32: {unobserved: 0.00473899095946, detected: 0.0459396808307, displaced: 0.00323193734487, unrecognised: 0.013620307382, missing: 0.932469083483}
          failure:
            unobserved:
              1: {unobserved: 0.999913671514, detected: 2.15821215396e-05, displaced: 2.15821215396e-05, unrecognised: 2.15821215396e-05, missing: 2.15821215396e-05}
              2: {unobserved: 0.999956271095, detected: 1.09322262516e-05, displaced: 1.09322262516e-05, unrecognised: 1.09322262516e-05, missing: 1.09322262516e-05}
              4: {unobserved: 0.964961588661, detected: 0.00875960283477, displaced: 0.00875960283477, unrecognised: 0.00875960283477, missing: 0.00875960283477}
              8: {unobserved: 0.978112893471, detected: 0.0054717766322, displaced: 0.0054717766322, unrecognised: 0.0054717766322, missing: 0.0054717766322}
              16: {unobserved: 0.964865146482, detected: 0.00878371337954, displaced: 0.00878371337954, unrecognised: 0.00878371337954, missing: 0.00878371337954}
              32: {unobserved: 0.999998215676, detected: 4.46080905631e-07, displaced: 4.46080905631e-07, unrecognised: 4.46080905631e-07, missing: 4.46080905631e-07}
            detected:
              1: {unobserved: 0.00559556290637, detected: 0.247882819355, displaced: 0.000718289918716, unrecognised: 0.728046105729, missing: 0.017757222091}
              2: {unobserved: 0.000167979019501, detected: 0.218776500264, displaced: 0.00104791970069, unrecognised: 0.777911761615, missing: 0.00209583940137}
              4: {unobserved: 0.0309501769432, detected: 0.101321001965, displaced: 0.00203776940119, unrecognised: 0.861615512889, missing: 0.00407553880237}
              8: {unobserved: 0.0142530169408, detected: 0.25918392152, displaced: 0.00272353365278, unrecognised: 0.718392460581, missing: 0.00544706730555}
              16: {unobserved: 0.0200831757036, detected: 0.236229948714, displaced: 0.00874925735979, unrecognised: 0.717439103503, missing: 0.0174985147196}
              32: {unobserved: 0.0474532530366, detected: 0.229631805072, displaced: 0.00850488166932, unrecognised: 0.697400296884, missing: 0.0170097633386}
            displaced:
              1: {unobserved: 0.0651102604195, detected: 0.0973342787995, displaced: 0.00120165776296, unrecognised: 0.833950487492, missing: 0.00240331552591}
              2: {unobserved: 0.00550887086806, detected: 0.103539564858, displaced: 0.00127826623282, unrecognised: 0.887116765575, missing: 0.00255653246563}
              4: {unobserved: 0.00424840316159, detected: 0.103670796072, displaced: 0.00127988637126, unrecognised: 0.888241141653, missing: 0.00255977274252}
              8: {unobserved: 0.00430089451791, detected: 0.103665331033, displaced: 0.00127981890165, unrecognised: 0.888194317744, missing: 0.0025596378033}
              16: {unobserved: 0.000153275967248, detected: 0.104097152502, displaced: 0.00128515003089, unrecognised: 0.891894121438, missing: 0.00257030006178}
              32: {unobserved: 0.000522108389702, detected: 0.104058752211, displaced: 0.00128467595323, unrecognised: 0.891565111539, missing: 0.00256935190645}
            unrecognised:
              1: {unobserved: 0.0508256738425, detected: 0.116443343354, displaced: 4.49899073554e-05, unrecognised: 0.832641002989, missing: 4.49899073554e-05}
              2: {unobserved: 0.0237282696799, detected: 0.10009494431, displaced: 4.07781779772e-05, unrecognised: 0.876095229654, missing: 4.07781779772e-05}
              4: {unobserved: 0.00403732252636, detected: 0.0773764696593, displaced: 6.91651707274e-05, unrecognised: 0.918447877473, missing: 6.91651707274e-05}
              8: {unobserved: 0.00111425433845, detected: 0.0350138488051, displaced: 5.99182773169e-05, unrecognised: 0.963752060302, missing: 5.99182773169e-05}
              16: {unobserved: 0.000854668653684, detected: 0.00297286959867, displaced: 5.94573919735e-05, unrecognised: 0.996053546964, missing: 5.94573919735e-05}
              32: {unobserved: 0.00557927697125, detected: 0.00533295757131, displaced: 0.000106659151426, unrecognised: 0.988874447155, missing: 0.000106659151426}
            missing:
              1: {unobserved: 0.00108827401993, detected: 0.166166678987, displaced: 0.166166678987, unrecognised: 0.50041168902, missing: 0.166166678987}
              2: {unobserved: 0.000236271327385, detected: 0.199952745735, displaced: 0.199952745735, unrecognised: 0.399905491469, missing: 0.199952745735}
              4: {unobserved: 0.00114789604813, detected: 0.19977042079, displaced: 0.19977042079, unrecognised: 0.399540841581, missing: 0.19977042079}
              8: {unobserved: 0.000300888314887, detected: 0.199939822337, displaced: 0.199939822337, unrecognised: 0.399879644674, missing: 0.199939822337}
              16: {unobserved: 0.000554808697693, detected: 0.19988903826, displaced: 0.19988903826, unrecognised: 0.399778076521, missing: 0.19988903826}
              32: {unobserved: 0.00473899095946, detected: 0.199052201808, displaced: 0.199052201808, unrecognised: 0.398104403616, missing: 0.199052201808}
        detection:
          success: {effect: 0.0733333333333, pose: 0.0566666666667, held: 0.188333333333, grip: 0.221666666667, still: 0.236666666667, seen: 0.223333333333}
          failure: {effect: 0.331707317073, pose: 0.0146341463415, held: 0.0146341463415, grip: 0.0146341463415, still: 0.0439024390244, seen: 0.580487804878}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        unobserved:
          1: {unobserved: 0.998135304699, detected: 1.96517400273e-05, displaced: 3.46795412247e-06, unrecognised: 1.46424729615e-05, missing: 0.00182693313391}
          2: {unobserved: 0.99816775888, detected: 0.000908889153703, displaced: 0.000900789978784, unrecognised: 7.32782492663e-06, missing: 1.52341623475e-05}
          4: {unobserved: 0.986415569472, detected: 0.00226615727721, displaced: 8.73009446148e-07, unrecognised: 0.0113097371583, missing: 7.66308291619e-06}
          8: {unobserved: 0.983810079777, detected: 0.0110464174218, displaced: 0.00128463624592, unrecognised: 2.09330071026e-06, missing: 0.00385677325453}
          16: {unobserved: 0.988974312979, detected: 0.000161451695975, displaced: 0.000160012988602, unrecognised: 0.00191775801761, missing: 0.00878646431915}
          32: {unobserved: 0.999176177783, detected: 1.12114835565e-06, displaced: 0.00010268924624, unrecognised: 8.35365441465e-07, missing: 0.000719176456498}
        detected:
          1: {unobserved: 0.00871449640762, detected: 0.858514914529, displaced: 0.0050765415563, unrecognised: 0.0517018344411, missing: 0.0759922130658}
          2: {unobserved: 0.00750866217167, detected: 0.938222864238, displaced: 0.00441962891729, unrecognised: 0.0157906965294, missing: 0.0340581481434}
          4: {unobserved: 0.00749033348144, detected: 0.968102714672, displaced: 0.00712664335999, unrecognised: 0.0105166020175, missing: 0.00676370646948}
          8: {unobserved: 0.0333437282073, detected: 0.950784203045, displaced: 0.00302104834418, unrecognised: 0.0108279005717, missing: 0.00202311983185}
          16: {unobserved: 0.00706993480665, detected: 0.985270902039, displaced: 0.000394213629956, unrecognised: 0.00725614224507, missing: 8.80727886807e-06}
          32: {unobserved: 0.0115407247066, detected: 0.983815999629, displaced: 4.3628311114e-06, unrecognised: 0.00462411714502, missing: 1.47956881169e-05}
        displaced:
          1: {unobserved: 0.0302205208389, detected: 0.0936516299972, displaced: 0.833845490263, unrecognised: 9.49553618499e-05, missing: 0.0421874035387}
          2: {unobserved: 0.00826330630208, detected: 0.0243936589676, displaced: 0.950703350072, unrecognised: 7.30152282856e-05, missing: 0.0165666694296}
          4: {unobserved: 0.00594776442622, detected: 0.000415788110115, displaced: 0.970493333484, unrecognised: 5.19735137644e-05, missing: 0.0230911404663}
          8: {unobserved: 0.00774161013224, detected: 0.0116423088037, displaced: 0.961310968548, unrecognised: 3.48478199275e-05, missing: 0.0192702646964}
          16: {unobserved: 0.000275896741046, detected: 0.000250303834233, displaced: 0.985541678654, unrecognised: 0.00343218722643, missing: 0.0104999335446}
          32: {unobserved: 0.000522108389702, detected: 0.00048091972791, displaced: 0.99836576474, unrecognised: 6.01149659887e-05, missing: 0.000571092176893}
        unrecognised:
          1: {unobserved: 0.0876694202298, detected: 0.532076330144, displaced: 0.00366551915407, unrecognised: 0.22687674909, missing: 0.149711981383}
          2: {unobserved: 0.0325370428633, detected: 0.32934355158, displaced: 0.0210403396835, unrecognised: 0.57099988056, missing: 0.0460791853129}
          4: {unobserved: 0.0258388641687, detected: 0.181080525797, displaced: 0.000658780169781, unrecognised: 0.78468116287, missing: 0.00774066699493}
          8: {unobserved: 0.0074655040676, detected: 0.107797954702, displaced: 0.000618595328803, unrecognised: 0.876849450788, missing: 0.00726849511343}
          16: {unobserved: 0.00273493969179, detected: 0.0717771070363, displaced: 0.00147994035126, unrecognised: 0.906618713793, missing: 0.0173892991273}
          32: {unobserved: 0.00557927697125, detected: 0.400244025451, displaced: 0.00825245413302, unrecognised: 0.488957907381, missing: 0.096966336063}
        missing:
          1: {unobserved: 0.0248126476545, detected: 0.364201704763, displaced: 0.0220049553876, unrecognised: 0.0880608980648, missing: 0.50091979413}
          2: {unobserved: 0.00430013815841, detected: 0.200264849412, displaced: 0.0120515215101, unrecognised: 0.0876225490923, missing: 0.695760941827}
          4: {unobserved: 0.0106754332476, detected: 0.149605478132, displaced: 0.010681227178, unrecognised: 0.0427932063524, missing: 0.78624465509}
          8: {unobserved: 0.000631865461262, detected: 0.0278450781804, displaced: 0.00606393509565, unrecognised: 0.00148091559489, missing: 0.963978205668}
          16: {unobserved: 0.000554808697693, detected: 0.00437074292376, displaced: 0.000307489451923, unrecognised: 0.00129584840453, missing: 0.993471110522}
          32: {unobserved: 0.00473899095946, detected: 0.0459396808307, displaced: 0.00323193734487, unrecognised: 0.013620307382, missing: 0.932469083483}
      failure:
        unobserved:
          1: {unobserved: 0.998135304699, detected: 0.000466173825256, displaced: 0.000466173825256, unrecognised: 0.000466173825256, missing: 0.000466173825256}
          2: {unobserved: 0.99816775888, detected: 0.00045806027994, displaced: 0.00045806027994, unrecognised: 0.00045806027994, missing: 0.00045806027994}
          4: {unobserved: 0.986415569472, detected: 0.00339610763197, displaced: 0.00339610763197, unrecognised: 0.00339610763197, missing: 0.00339610763197}
          8: {unobserved: 0.983810079777, detected: 0.00404748005574, displaced: 0.00404748005574, unrecognised: 0.00404748005574, missing: 0.00404748005574}
          16: {unobserved: 0.988974312979, detected: 0.00275642175534, displaced: 0.00275642175534, unrecognised: 0.00275642175534, missing: 0.00275642175534}
          32: {unobserved: 0.999176177783, detected: 0.000205955554134, displaced: 0.000205955554134, unrecognised: 0.000205955554134, missing: 0.000205955554134}
        detected:
          1: {unobserved: 0.00871449640762, detected: 0.247105338884, displaced: 0.000716037013955, unrecognised: 0.725762600844, missing: 0.0177015268499}
          2: {unobserved: 0.00750866217167, detected: 0.304695564, displaced: 0.00145946426532, unrecognised: 0.683417381033, missing: 0.00291892853064}
          4: {unobserved: 0.00749033348144, detected: 0.103773894261, displaced: 0.00208710200517, unrecognised: 0.882474466242, missing: 0.00417420401034}
          8: {unobserved: 0.0333437282073, detected: 0.254164372391, displaced: 0.00267078766878, unrecognised: 0.704479536396, missing: 0.00534157533756}
          16: {unobserved: 0.00706993480665, detected: 0.239367069288, displaced: 0.00886544701065, unrecognised: 0.726966654874, missing: 0.0177308940213}
          32: {unobserved: 0.0115407247066, detected: 0.23828928958, displaced: 0.00882552924369, unrecognised: 0.723693397983, missing: 0.0176510584874}
        displaced:
          1: {unobserved: 0.0302205208389, detected: 0.100966758113, displaced: 0.00124650318658, unrecognised: 0.865073211488, missing: 0.00249300637316}
          2: {unobserved: 0.00826330630208, detected: 0.103252792017, displaced: 0.00127472582738, unrecognised: 0.884659724198, missing: 0.00254945165475}
          4: {unobserved: 0.00594776442622, detected: 0.103493870285, displaced: 0.00127770210228, unrecognised: 0.886725258982, missing: 0.00255540420456}
          8: {unobserved: 0.00774161013224, detected: 0.103307107428, displaced: 0.001275396388, unrecognised: 0.885125093275, missing: 0.00255079277601}
          16: {unobserved: 0.000275896741046, detected: 0.104084386072, displaced: 0.00128499242064, unrecognised: 0.891784739925, missing: 0.00256998484128}
          32: {unobserved: 0.000522108389702, detected: 0.104058752211, displaced: 0.00128467595323, unrecognised: 0.891565111539, missing: 0.00256935190645}
        unrecognised:
          1: {unobserved: 0.0876694202298, detected: 0.160994831068, displaced: 6.22031481219e-05, unrecognised: 0.751211342406, missing: 6.22031481219e-05}
          2: {unobserved: 0.0325370428633, detected: 0.140202900781, displaced: 5.71179581581e-05, unrecognised: 0.82714582044, missing: 5.71179581581e-05}
          4: {unobserved: 0.0258388641687, detected: 0.0756827050599, displaced: 6.76511507908e-05, unrecognised: 0.89834312847, missing: 6.76511507908e-05}
          8: {unobserved: 0.0074655040676, detected: 0.0347912190412, displaced: 5.95372968652e-05, unrecognised: 0.957624202297, missing: 5.95372968652e-05}
          16: {unobserved: 0.00273493969179, detected: 0.00296727501655, displaced: 5.93455003311e-05, unrecognised: 0.994179094291, missing: 5.93455003311e-05}
          32: {unobserved: 0.00557927697125, detected: 0.00533295757131, displaced: 0.000106659151426, unrecognised: 0.988874447155, missing: 0.000106659151426}
        missing:
          1: {unobserved: 0.0248126476545, detected: 0.162220183741, displaced: 0.162220183741, unrecognised: 0.488526801123, missing: 0.162220183741}
          2: {unobserved: 0.00430013815841, detected: 0.199139972368, displaced: 0.199139972368, unrecognised: 0.398279944737, missing: 0.199139972368}
          4: {unobserved: 0.0106754332476, detected: 0.19786491335, displaced: 0.19786491335, unrecognised: 0.395729826701, missing: 0.19786491335}
          8: {unobserved: 0.000631865461262, detected: 0.199873626908, displaced: 0.199873626908, unrecognised: 0.399747253815, missing: 0.199873626908}
          16: {unobserved: 0.000554808697693, detected: 0.19988903826, displaced: 0.19988903826, unrecognised: 0.399778076521, missing: 0.19988903826}
          32: {unobserved: 0.00473899095946, detected: 0.199052201808, displaced: 0.199052201808, unrecognised: 0.398104403616, missing: 0.199052201808}
  gripper:
    prior: 0.0826446280992
    onset: 0.0804953560372
    recovery: 0.0217391304348
    tick_onset: 0.122807017544
    evidence_weight: 1
    cpt:
      success: {idle: 0.498537137824, holding: 0.496621654884, weak: 3.31589540552e-05, empty: 0.00308378272713, closed_empty: 0.00169110665681, off_command: 3.31589540552e-05}
      failure: {idle: 0.498537137824, holding: 0.122757126604, weak: 0.0276203534858, empty: 0.275589749225, closed_empty: 0.0509442075406, off_command: 0.0245514253208}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.134328358209, pose: 0.373134328358, held: 0.208955223881, grip: 0.0149253731343, still: 0.149253731343, seen: 0.119402985075}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
    by_action:  # the emissions within these actions
      move-to-loc:
        onset: 0.190677674579
        evidence_weight: 1
        cpt:
          success: {idle: 0.0018351060288, holding: 0.997843706975, weak: 6.20975854005e-08, empty: 0.000317895824171, closed_empty: 3.16697685543e-06, off_command: 6.20975854005e-08}
          failure: {idle: 0.0018351060288, holding: 0.280450053151, weak: 0.038596589683, empty: 0.671045542446, closed_empty: 0.00544743757155, off_command: 0.00262527111882}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.933075749125, holding: 0.0588149860909, weak: 8.77553984268e-07, empty: 8.77553984268e-07, closed_empty: 0.00810663212251, off_command: 8.77553984268e-07}
              2: {idle: 0.996489639083, holding: 0.00181910585247, weak: 7.26424933196e-07, empty: 7.26424933196e-07, closed_empty: 0.00168907578943, off_command: 7.26424933196e-07}
              4: {idle: 0.998772691032, holding: 5.07952233977e-05, weak: 2.53976116988e-07, empty: 2.53976116988e-07, closed_empty: 0.00117575181592, off_command: 2.53976116988e-07}
              8: {idle: 0.999367599875, holding: 0.000564642968865, weak: 2.82321484432e-06, empty: 2.82321484432e-06, closed_empty: 5.92875117308e-05, off_command: 2.82321484432e-06}
              16: {idle: 0.997920499853, holding: 0.00207525083077, weak: 1.77054852696e-07, empty: 1.77054852696e-07, closed_empty: 3.71815190662e-06, off_command: 1.77054852696e-07}
              32: {idle: 0.928659254151, holding: 0.0660997104568, weak: 1.74826667982e-07, empty: 1.74826667982e-07, closed_empty: 0.00524051091248, off_command: 1.74826667982e-07}
            holding:
              1: {idle: 0.000784921877772, holding: 0.999214617623, weak: 5.7562351772e-08, empty: 2.8781175886e-07, closed_empty: 5.7562351772e-08, off_command: 5.7562351772e-08}
              2: {idle: 0.000570726895348, holding: 0.999429143985, weak: 1.61399251068e-08, empty: 8.06996255339e-08, closed_empty: 1.61399251068e-08, off_command: 1.61399251068e-08}
              4: {idle: 0.000158342411567, holding: 0.996485392995, weak: 4.90070644566e-09, empty: 0.00335624989088, closed_empty: 4.90070644566e-09, off_command: 4.90070644566e-09}
              8: {idle: 6.77415313814e-05, holding: 0.999927863329, weak: 1.78992496331e-09, empty: 4.38976954393e-06, closed_empty: 1.78992496331e-09, off_command: 1.78992496331e-09}
              16: {idle: 0.000169153834261, holding: 0.999830840952, weak: 6.51766494257e-10, empty: 3.25883247128e-09, closed_empty: 6.51766494257e-10, off_command: 6.51766494257e-10}
              32: {idle: 0.000156141831325, holding: 0.999841502748, weak: 4.80406218462e-10, empty: 2.35397896783e-06, closed_empty: 4.80406218462e-10, off_command: 4.80406218462e-10}
            weak:
              1: {idle: 0.0174165457184, holding: 0.973097427414, weak: 6.49727867673e-05, empty: 0.00604246916936, closed_empty: 0.00331361212513, off_command: 6.49727867673e-05}
              2: {idle: 0.0181132075472, holding: 0.972407491276, weak: 6.49267203897e-05, empty: 0.00603818499624, closed_empty: 0.00331126273987, off_command: 6.49267203897e-05}
              4: {idle: 0.019688269073, holding: 0.97084763566, weak: 6.48225703185e-05, empty: 0.00602849903962, closed_empty: 0.00330595108624, off_command: 6.48225703185e-05}
              8: {idle: 0.0266370699223, holding: 0.96396591971, weak: 6.43630847106e-05, empty: 0.00598576687808, closed_empty: 0.00328251732024, off_command: 6.43630847106e-05}
              16: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
              32: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
            empty:
              1: {idle: 0.000323214185511, holding: 0.349544887928, weak: 0.0032003919991, empty: 0.640530721889, closed_empty: 0.0032003919991, off_command: 0.0032003919991}
              2: {idle: 0.000274763016898, holding: 0.0152731161593, weak: 0.00305462323185, empty: 0.975288251128, closed_empty: 0.00305462323185, off_command: 0.00305462323185}
              4: {idle: 0.000514072741293, holding: 0.00883616682593, weak: 0.00176723336519, empty: 0.985348060337, closed_empty: 0.00176723336519, off_command: 0.00176723336519}
              8: {idle: 0.000370610580932, holding: 0.0111959638082, weak: 0.00223919276163, empty: 0.981715847326, closed_empty: 0.00223919276163, off_command: 0.00223919276163}
              16: {idle: 0.000473354108319, holding: 0.0561531823535, weak: 0.0112306364707, empty: 0.909681554126, closed_empty: 0.0112306364707, off_command: 0.0112306364707}
              32: {idle: 0.000590231665929, holding: 0.0561466161985, weak: 0.0112293232397, empty: 0.909575182416, closed_empty: 0.0112293232397, off_command: 0.0112293232397}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00626493502102, weak: 0.00626493502102, empty: 0.00626493502102, closed_empty: 0.862081162789, off_command: 0.00626493502102}
              2: {idle: 0.14658210007, holding: 0.00732416577805, weak: 0.00732416577805, empty: 0.00732416577805, closed_empty: 0.824121236817, off_command: 0.00732416577805}
              4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
              8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
              16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
              32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
            off_command:
              1: {idle: 0.211764705882, holding: 0.780625537261, weak: 5.21216223049e-05, empty: 0.00484731087436, closed_empty: 0.00265820273755, off_command: 5.21216223049e-05}
              2: {idle: 0.0840336134454, holding: 0.907123492126, weak: 6.05677700559e-05, empty: 0.00563280261519, closed_empty: 0.00308895627285, off_command: 6.05677700559e-05}
              4: {idle: 0.0735294117647, holding: 0.917526284467, weak: 6.12623545748e-05, empty: 0.00569739897546, closed_empty: 0.00312438008332, off_command: 6.12623545748e-05}
              8: {idle: 0.0588235294118, holding: 0.932090193745, weak: 6.22347729014e-05, empty: 0.00578783387983, closed_empty: 0.00317397341797, off_command: 6.22347729014e-05}
              16: {idle: 0.0420168067227, holding: 0.94873466149, weak: 6.33461081318e-05, empty: 0.00589118805626, closed_empty: 0.00323065151472, off_command: 6.33461081318e-05}
              32: {idle: 0.12091503268, holding: 0.870598132352, weak: 5.81290066336e-05, empty: 0.00540599761693, closed_empty: 0.00296457933831, off_command: 5.81290066336e-05}
          failure:
            idle:
              1: {idle: 0.933075749125, holding: 0.0161541295216, weak: 0.00230773278881, empty: 0.0369237246209, closed_empty: 0.00230773278881, off_command: 0.00923093115523}
              2: {idle: 0.996489639083, holding: 7.50741060322e-05, weak: 1.07248722903e-05, empty: 0.000171597956645, closed_empty: 1.07248722903e-05, off_command: 0.00324223910944}
              4: {idle: 0.998772691032, holding: 0.000296246992197, weak: 4.23209988852e-05, empty: 0.000677135982164, closed_empty: 4.23209988852e-05, off_command: 0.000169283995541}
              8: {idle: 0.999367599875, holding: 7.07585588762e-06, weak: 1.01083655537e-06, empty: 1.6173384886e-05, closed_empty: 1.01083655537e-06, off_command: 0.000607129211245}
              16: {idle: 0.997920499853, holding: 6.02633335474e-06, weak: 8.60904764963e-07, empty: 0.00206830838529, closed_empty: 8.60904764963e-07, off_command: 3.44361905985e-06}
              32: {idle: 0.928659254151, holding: 0.0328099177652, weak: 1.82595680536e-05, empty: 0.0384212706758, closed_empty: 1.82595680536e-05, off_command: 7.30382722145e-05}
            holding:
              1: {idle: 0.000784921877772, holding: 0.846184064118, weak: 0.0919424429056, empty: 0.058669795155, closed_empty: 0.00120938797164, off_command: 0.00120938797164}
              2: {idle: 0.000570726895348, holding: 0.799193679372, weak: 0.0268665635204, empty: 0.172662238055, closed_empty: 0.000353396078394, off_command: 0.000353396078394}
              4: {idle: 0.000158342411567, holding: 0.633847517403, weak: 0.0738499536926, empty: 0.291601581779, closed_empty: 0.000271302356501, off_command: 0.000271302356501}
              8: {idle: 6.77415313814e-05, holding: 0.558746015994, weak: 0.00880738826097, empty: 0.431954524177, closed_empty: 0.000212165018491, off_command: 0.000212165018491}
              16: {idle: 0.000169153834261, holding: 0.989851547112, weak: 0.00303717797288, empty: 0.00607435594577, closed_empty: 0.000433882567555, off_command: 0.000433882567555}
              32: {idle: 0.000156141831325, holding: 0.972010430984, weak: 0.0084710430561, empty: 0.0169420861122, closed_empty: 0.00121014900801, off_command: 0.00121014900801}
            weak:
              1: {idle: 0.0174165457184, holding: 0.0296560887481, weak: 0.810965800833, empty: 0.130099129201, closed_empty: 0.00593121774962, off_command: 0.00593121774962}
              2: {idle: 0.0181132075472, holding: 0.137425536213, weak: 0.739643714883, empty: 0.0916885329024, closed_empty: 0.00656450422745, off_command: 0.00656450422745}
              4: {idle: 0.019688269073, holding: 0.0951209700278, weak: 0.709619696261, empty: 0.16090018922, closed_empty: 0.0073354377088, off_command: 0.0073354377088}
              8: {idle: 0.0266370699223, holding: 0.147045766639, weak: 0.735599412246, empty: 0.0680383133946, closed_empty: 0.0113397188991, off_command: 0.0113397188991}
              16: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
              32: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
            empty:
              1: {idle: 0.000323214185511, holding: 9.14195490712e-05, weak: 0.013031673881, empty: 0.986188014188, closed_empty: 0.000274258647214, off_command: 9.14195490712e-05}
              2: {idle: 0.000274763016898, holding: 7.45456563438e-05, weak: 0.0106263342205, empty: 0.983599371512, closed_empty: 0.00535043993842, off_command: 7.45456563438e-05}
              4: {idle: 0.000514072741293, holding: 0.000264349507835, weak: 0.00132174753917, empty: 0.978662059129, closed_empty: 0.0189734215753, off_command: 0.000264349507835}
              8: {idle: 0.000370610580932, holding: 0.000146853537944, weak: 0.000734267689718, empty: 0.99816085404, closed_empty: 0.000440560613831, off_command: 0.000146853537944}
              16: {idle: 0.000473354108319, holding: 0.000153022671536, weak: 0.000765113357682, empty: 0.997996419176, closed_empty: 0.000459068014609, off_command: 0.000153022671536}
              32: {idle: 0.000590231665929, holding: 0.00019381906086, weak: 0.000969095304301, empty: 0.997471577725, closed_empty: 0.000581457182581, off_command: 0.00019381906086}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00768364549583, weak: 0.00768364549583, empty: 0.00768364549583, closed_empty: 0.856406320889, off_command: 0.00768364549583}
              2: {idle: 0.14658210007, holding: 0.0058486663616, weak: 0.0058486663616, empty: 0.0058486663616, closed_empty: 0.830023234483, off_command: 0.0058486663616}
              4: {idle: 0.0418604651163, holding: 0.00463242321459, weak: 0.00463242321459, empty: 0.00463242321459, closed_empty: 0.939609842025, off_command: 0.00463242321459}
              8: {idle: 0.0299003322259, holding: 0.00295162170722, weak: 0.00295162170722, empty: 0.00295162170722, closed_empty: 0.958293180945, off_command: 0.00295162170722}
              16: {idle: 0.0214669051878, holding: 0.00197210347865, weak: 0.00197210347865, empty: 0.00197210347865, closed_empty: 0.970644680898, off_command: 0.00197210347865}
              32: {idle: 0.0239202657807, holding: 0.00224246528706, weak: 0.00224246528706, empty: 0.00224246528706, closed_empty: 0.967109873071, off_command: 0.00224246528706}
            off_command:
              1: {idle: 0.211764705882, holding: 0.016226817422, weak: 0.016226817422, empty: 0.016226817422, closed_empty: 0.016226817422, off_command: 0.72332802443}
              2: {idle: 0.0840336134454, holding: 0.0163122159433, weak: 0.0163122159433, empty: 0.0163122159433, closed_empty: 0.0163122159433, off_command: 0.850717522781}
              4: {idle: 0.0735294117647, holding: 0.0129931850789, weak: 0.0129931850789, empty: 0.0129931850789, closed_empty: 0.0129931850789, off_command: 0.87449784792}
              8: {idle: 0.0588235294118, holding: 0.00926275516625, weak: 0.00926275516625, empty: 0.00926275516625, closed_empty: 0.00926275516625, off_command: 0.904125449923}
              16: {idle: 0.0420168067227, holding: 0.00590555171412, weak: 0.00590555171412, empty: 0.00590555171412, closed_empty: 0.00590555171412, off_command: 0.934360986421}
              32: {idle: 0.12091503268, holding: 0.0111445248716, weak: 0.0111445248716, empty: 0.0111445248716, closed_empty: 0.0111445248716, off_command: 0.834506867834}
        detection:
          success: {effect: 0.0268656716418, pose: 0.874626865672, held: 0.0417910447761, grip: 0.00298507462687, still: 0.0298507462687, seen: 0.0238805970149}
          failure: {effect: 0.0104347826087, pose: 0.00521739130435, held: 0.678260869565, grip: 0.295652173913, still: 0.00521739130435, seen: 0.00521739130435}
      observe:
        onset: 0.00223598211214
        evidence_weight: 1
        cpt:
          success: {idle: 0.679517951339, holding: 0.296492661889, weak: 5.42182153739e-08, empty: 0.0239865132061, closed_empty: 2.76512898407e-06, off_command: 5.42182153739e-08}
          failure: {idle: 0.679517951339, holding: 0.0794906782084, weak: 0.0194902791818, empty: 0.180469510806, closed_empty: 0.0409582744043, off_command: 7.33060606927e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.993676448736, holding: 0.0055573215204, weak: 8.29184867025e-08, empty: 8.29184867025e-08, closed_empty: 0.000765980987954, off_command: 8.29184867025e-08}
              2: {idle: 0.999825932517, holding: 9.02035959903e-05, weak: 3.60210710675e-08, empty: 3.60210710675e-08, closed_empty: 8.37558242692e-05, off_command: 3.60210710675e-08}
              4: {idle: 0.99996879723, holding: 1.29140398468e-06, weak: 6.45701992339e-09, empty: 6.45701992339e-09, closed_empty: 2.98919953199e-05, off_command: 6.45701992339e-09}
              8: {idle: 0.99999138615, holding: 7.69093714701e-06, weak: 3.84546857351e-08, empty: 3.84546857351e-08, closed_empty: 8.07548400436e-07, off_command: 3.84546857351e-08}
              16: {idle: 0.999980132164, holding: 1.98272372366e-05, weak: 1.69160687289e-09, empty: 1.69160687289e-09, closed_empty: 3.55237443306e-08, off_command: 1.69160687289e-09}
              32: {idle: 0.998971046935, holding: 0.000953361208512, weak: 2.52153848051e-09, empty: 2.52153848051e-09, closed_empty: 7.55842920069e-05, off_command: 2.52153848051e-09}
            holding:
              1: {idle: 0.00148098467504, holding: 0.998517845471, weak: 1.46231711044e-07, empty: 7.31158555218e-07, closed_empty: 1.46231711044e-07, off_command: 1.46231711044e-07}
              2: {idle: 0.00121279465262, holding: 0.998786876907, weak: 4.10550489967e-08, empty: 2.05275244983e-07, closed_empty: 4.10550489967e-08, off_command: 4.10550489967e-08}
              4: {idle: 0.000311736622773, holding: 0.999660587282, weak: 1.12711177799e-08, empty: 2.76422814199e-05, closed_empty: 1.12711177799e-08, off_command: 1.12711177799e-08}
              8: {idle: 0.000104919543554, holding: 0.999887028771, weak: 3.27905702101e-09, empty: 8.04184808787e-06, closed_empty: 3.27905702101e-09, off_command: 3.27905702101e-09}
              16: {idle: 0.000353353696906, holding: 0.999646633999, weak: 1.5380643238e-09, empty: 7.690321619e-09, closed_empty: 1.5380643238e-09, off_command: 1.5380643238e-09}
              32: {idle: 0.000689542474462, holding: 0.999299234893, weak: 2.28894292304e-09, empty: 1.12157655175e-05, closed_empty: 2.28894292304e-09, off_command: 2.28894292304e-09}
            weak:
              1: {idle: 0.0102915951973, holding: 0.980153592457, weak: 6.54439201747e-05, empty: 0.00608628457625, closed_empty: 0.00333763992891, off_command: 6.54439201747e-05}
              2: {idle: 0.00905660377358, holding: 0.981376661065, weak: 6.55255832987e-05, empty: 0.00609387924678, closed_empty: 0.00334180474823, off_command: 6.55255832987e-05}
              4: {idle: 0.0102721403859, holding: 0.980172859449, weak: 6.54452066134e-05, empty: 0.00608640421504, closed_empty: 0.00333770553728, off_command: 6.54452066134e-05}
              8: {idle: 0.0188026375922, holding: 0.971724717105, weak: 6.48811322097e-05, empty: 0.00603394529551, closed_empty: 0.0033089377427, off_command: 6.48811322097e-05}
              16: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
              32: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
            empty:
              1: {idle: 0.000212640911521, holding: 0.103307321179, weak: 0.00159991102016, empty: 0.891680304849, closed_empty: 0.00159991102016, off_command: 0.00159991102016}
              2: {idle: 0.000113695041475, holding: 0.00416440117227, weak: 0.000832880234453, empty: 0.993223263083, closed_empty: 0.000832880234453, off_command: 0.000832880234453}
              4: {idle: 6.63319666184e-05, holding: 0.00139520493828, weak: 0.000279040987656, empty: 0.997701340132, closed_empty: 0.000279040987656, off_command: 0.000279040987656}
              8: {idle: 3.44754028774e-05, holding: 0.00223928154485, weak: 0.000447856308969, empty: 0.996382674125, closed_empty: 0.000447856308969, off_command: 0.000447856308969}
              16: {idle: 5.62400920775e-05, holding: 0.0561766157252, weak: 0.011235323145, empty: 0.910061174748, closed_empty: 0.011235323145, off_command: 0.011235323145}
              32: {idle: 8.74417282858e-05, holding: 0.0561748628243, weak: 0.0112349725649, empty: 0.910032777753, closed_empty: 0.0112349725649, off_command: 0.0112349725649}
            closed_empty:
              1: {idle: 0.0967363689662, holding: 0.00637879274527, weak: 0.00637879274527, empty: 0.00637879274527, closed_empty: 0.877748460053, off_command: 0.00637879274527}
              2: {idle: 0.109936575053, holding: 0.00763866340023, weak: 0.00763866340023, empty: 0.00763866340023, closed_empty: 0.859508771346, off_command: 0.00763866340023}
              4: {idle: 0.0251162790698, holding: 0.027853820598, weak: 0.027853820598, empty: 0.027853820598, closed_empty: 0.863468438538, off_command: 0.027853820598}
              8: {idle: 0.0128144280968, holding: 0.0282053020544, weak: 0.0282053020544, empty: 0.0282053020544, closed_empty: 0.874364363686, off_command: 0.0282053020544}
              16: {idle: 0.00660520159626, holding: 0.0283827085258, weak: 0.0283827085258, empty: 0.0283827085258, closed_empty: 0.8798639643, off_command: 0.0283827085258}
              32: {idle: 0.00820123398196, holding: 0.0283371076005, weak: 0.0283371076005, empty: 0.0283371076005, closed_empty: 0.878450335616, off_command: 0.0283371076005}
            off_command:
              1: {idle: 0.211764705882, holding: 0.780625537261, weak: 5.21216223049e-05, empty: 0.00484731087436, closed_empty: 0.00265820273755, off_command: 5.21216223049e-05}
              2: {idle: 0.0840336134454, holding: 0.907123492126, weak: 6.05677700559e-05, empty: 0.00563280261519, closed_empty: 0.00308895627285, off_command: 6.05677700559e-05}
              4: {idle: 0.0735294117647, holding: 0.917526284467, weak: 6.12623545748e-05, empty: 0.00569739897546, closed_empty: 0.00312438008332, off_command: 6.12623545748e-05}
              8: {idle: 0.0588235294118, holding: 0.932090193745, weak: 6.22347729014e-05, empty: 0.00578783387983, closed_empty: 0.00317397341797, off_command: 6.22347729014e-05}
              16: {idle: 0.0420168067227, holding: 0.94873466149, weak: 6.33461081318e-05, empty: 0.00589118805626, closed_empty: 0.00323065151472, off_command: 6.33461081318e-05}
              32: {idle: 0.12091503268, holding: 0.870598132352, weak: 5.81290066336e-05, empty: 0.00540599761693, closed_empty: 0.00296457933831, off_command: 5.81290066336e-05}
          failure:
            idle:
              1: {idle: 0.993676448736, holding: 0.00152637444299, weak: 0.000218053491856, empty: 0.00348885586969, closed_empty: 0.000218053491856, off_command: 0.000872213967423}
              2: {idle: 0.999825932517, holding: 3.72268294375e-06, weak: 5.31811849107e-07, empty: 8.50898958571e-06, closed_empty: 5.31811849107e-07, off_command: 0.000160772187245}
              4: {idle: 0.99996879723, holding: 7.53170319144e-06, weak: 1.07595759878e-06, empty: 1.72153215804e-05, closed_empty: 1.07595759878e-06, off_command: 4.30383039511e-06}
              8: {idle: 0.99999138615, holding: 9.63794218519e-08, weak: 1.3768488836e-08, empty: 2.20295821376e-07, closed_empty: 1.3768488836e-08, off_command: 8.26963738359e-06}
              16: {idle: 0.999980132164, holding: 5.75764333258e-08, weak: 8.22520476083e-09, empty: 1.97609081398e-05, closed_empty: 8.22520476083e-09, off_command: 3.29008190433e-08}
              32: {idle: 0.998971046935, holding: 0.000473219967767, weak: 2.6335915462e-07, empty: 0.000554152942439, closed_empty: 2.6335915462e-07, off_command: 1.05343661848e-06}
            holding:
              1: {idle: 0.00148098467504, holding: 0.816285592721, weak: 0.159434983273, empty: 0.0218957448397, closed_empty: 0.000451347245532, off_command: 0.000451347245532}
              2: {idle: 0.00121279465262, holding: 0.858872939518, weak: 0.118918888296, empty: 0.0205015077678, closed_empty: 0.000246934882723, off_command: 0.000246934882723}
              4: {idle: 0.000311736622773, holding: 0.971416747337, weak: 0.00600126417882, empty: 0.021981117719, closed_empty: 0.000144567071161, off_command: 0.000144567071161}
              8: {idle: 0.000104919543554, holding: 0.986138983065, weak: 0.0021582678963, empty: 0.0114938465816, closed_empty: 5.19914570083e-05, off_command: 5.19914570083e-05}
              16: {idle: 0.000353353696906, holding: 0.997923197219, weak: 0.000524527982018, empty: 0.00104905596404, closed_empty: 7.49325688598e-05, off_command: 7.49325688598e-05}
              32: {idle: 0.000689542474462, holding: 0.992449141778, weak: 0.00208822653199, empty: 0.00417645306397, closed_empty: 0.000298318075998, off_command: 0.000298318075998}
            weak:
              1: {idle: 0.0102915951973, holding: 0.0129488874859, weak: 0.790179004043, empty: 0.181400958279, closed_empty: 0.00258977749717, off_command: 0.00258977749717}
              2: {idle: 0.00905660377358, holding: 0.156443025997, weak: 0.744280485356, empty: 0.0858568405554, closed_empty: 0.00218152215911, off_command: 0.00218152215911}
              4: {idle: 0.0102721403859, holding: 0.092086425765, weak: 0.71862920983, empty: 0.173851596507, closed_empty: 0.00258031375566, off_command: 0.00258031375566}
              8: {idle: 0.0188026375922, holding: 0.170373857714, weak: 0.761555667041, empty: 0.0369508782397, closed_empty: 0.00615847970662, off_command: 0.00615847970662}
              16: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
              32: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
            empty:
              1: {idle: 0.000212640911521, holding: 6.85683971921e-05, weak: 0.0931039289122, empty: 0.90634058819, closed_empty: 0.000205705191576, off_command: 6.85683971921e-05}
              2: {idle: 0.000113695041475, holding: 3.72754186865e-05, weak: 0.0608678636388, empty: 0.908491320954, closed_empty: 0.0304525695287, off_command: 3.72754186865e-05}
              4: {idle: 6.63319666184e-05, holding: 2.88378324824e-05, weak: 0.000144189162412, empty: 0.979480364833, closed_empty: 0.0202514383726, off_command: 2.88378324824e-05}
              8: {idle: 3.44754028774e-05, holding: 8.90010748987e-06, weak: 4.45005374493e-05, empty: 0.999876523522, closed_empty: 2.67003224696e-05, off_command: 8.90010748987e-06}
              16: {idle: 5.62400920775e-05, holding: 9.66433516927e-06, weak: 4.83216758463e-05, empty: 0.999847116556, closed_empty: 2.89930055078e-05, off_command: 9.66433516927e-06}
              32: {idle: 8.74417282858e-05, holding: 1.55049011576e-05, weak: 7.75245057881e-05, empty: 0.99975750926, closed_empty: 4.65147034729e-05, off_command: 1.55049011576e-05}
            closed_empty:
              1: {idle: 0.0967363689662, holding: 0.00568660715995, weak: 0.00568660715995, empty: 0.00568660715995, closed_empty: 0.880517202394, off_command: 0.00568660715995}
              2: {idle: 0.109936575053, holding: 0.00342460158308, weak: 0.00342460158308, empty: 0.00342460158308, closed_empty: 0.876365018615, off_command: 0.00342460158308}
              4: {idle: 0.0251162790698, holding: 0.00197081712945, weak: 0.00197081712945, empty: 0.00197081712945, closed_empty: 0.967000452412, off_command: 0.00197081712945}
              8: {idle: 0.0128144280968, holding: 0.000801205822737, weak: 0.000801205822737, empty: 0.000801205822737, closed_empty: 0.983980748612, off_command: 0.000801205822737}
              16: {idle: 0.00660520159626, holding: 0.000357591585868, weak: 0.000357591585868, empty: 0.000357591585868, closed_empty: 0.99196443206, off_command: 0.000357591585868}
              32: {idle: 0.00820123398196, holding: 0.000462441939028, weak: 0.000462441939028, empty: 0.000462441939028, closed_empty: 0.989948998262, off_command: 0.000462441939028}
            off_command:
              1: {idle: 0.211764705882, holding: 0.016226817422, weak: 0.016226817422, empty: 0.016226817422, closed_empty: 0.016226817422, off_command: 0.72332802443}
              2: {idle: 0.0840336134454, holding: 0.0163122159433, weak: 0.0163122159433, empty: 0.0163122159433, closed_empty: 0.0163122159433, off_command: 0.850717522781}
              4: {idle: 0.0735294117647, holding: 0.0129931850789, weak: 0.0129931850789, empty: 0.0129931850789, closed_empty: 0.0129931850789, off_command: 0.87449784792}
              8: {idle: 0.0588235294118, holding: 0.00926275516625, weak: 0.00926275516625, empty: 0.00926275516625, closed_empty: 0.00926275516625, off_command: 0.904125449923}
              16: {idle: 0.0420168067227, holding: 0.00590555171412, weak: 0.00590555171412, empty: 0.00590555171412, closed_empty: 0.00590555171412, off_command: 0.934360986421}
              32: {idle: 0.12091503268, holding: 0.0111445248716, weak: 0.0111445248716, empty: 0.0111445248716, closed_empty: 0.0111445248716, off_command: 0.834506867834}
      pick-up:
        onset: 0.0854321814074
        evidence_weight: 1
        cpt:
          success: {idle: 0.5964898532, holding: 0.399510306679, weak: 1.5906421022e-08, empty: 1.47929715504e-06, closed_empty: 0.00399832901093, off_command: 1.5906421022e-08}
          failure: {idle: 0.5964898532, holding: 0.071997649368, weak: 0.000636809218607, empty: 0.179272406306, closed_empty: 0.00117455922543, off_command: 0.150428722683}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.872441165998, holding: 0.112097220524, weak: 2.01080090122e-08, empty: 2.01080090122e-08, closed_empty: 0.015461553154, off_command: 2.01080090122e-08}
              2: {idle: 0.993209543904, holding: 0.00339651672458, weak: 1.4644052123e-08, empty: 1.4644052123e-08, closed_empty: 0.00339389543925, off_command: 1.4644052123e-08}
              4: {idle: 0.997668139227, holding: 3.54038622316e-07, weak: 1.77019311158e-09, empty: 1.77019311158e-09, closed_empty: 0.0023315014235, off_command: 1.77019311158e-09}
              8: {idle: 0.998800006694, holding: 0.0010714225949, weak: 5.35711297452e-06, empty: 5.35711297452e-06, closed_empty: 0.000112499372465, off_command: 5.35711297452e-06}
              16: {idle: 0.995986146687, holding: 0.00401383289692, weak: 8.50683851928e-10, empty: 8.50683851928e-10, closed_empty: 1.78643608905e-08, off_command: 8.50683851928e-10}
              32: {idle: 0.837707407355, holding: 0.150372790463, weak: 9.59478755262e-10, empty: 9.59478755262e-10, closed_empty: 0.0119197993037, off_command: 9.59478755262e-10}
            holding:
              1: {idle: 0.0141865999437, holding: 0.985813188686, weak: 2.64212753433e-08, empty: 1.32106376716e-07, closed_empty: 2.64212753433e-08, off_command: 2.64212753433e-08}
              2: {idle: 0.0201159452343, holding: 0.979883997593, weak: 7.14657575451e-09, empty: 3.57328787726e-08, closed_empty: 7.14657575451e-09, off_command: 7.14657575451e-09}
              4: {idle: 0.00941238699552, holding: 0.990582769831, weak: 1.97238740001e-09, empty: 4.83725648552e-06, closed_empty: 1.97238740001e-09, off_command: 1.97238740001e-09}
              8: {idle: 0.00360140379702, holding: 0.996397183766, weak: 5.75216572241e-10, empty: 1.41071175705e-06, closed_empty: 5.75216572241e-10, off_command: 5.75216572241e-10}
              16: {idle: 0.00381383406264, holding: 0.996186164056, weak: 2.35153657838e-10, empty: 1.17576828919e-09, closed_empty: 2.35153657838e-10, off_command: 2.35153657838e-10}
              32: {idle: 0.0178131805903, holding: 0.981651704861, weak: 1.0914076317e-07, empty: 0.000534787126314, closed_empty: 1.0914076317e-07, off_command: 1.0914076317e-07}
            weak:
              1: {idle: 0.0188679245283, holding: 0.97166006046, weak: 6.48768151472e-05, empty: 0.00603354380869, closed_empty: 0.00330871757251, off_command: 6.48768151472e-05}
              2: {idle: 0.0181132075472, holding: 0.972407491276, weak: 6.49267203897e-05, empty: 0.00603818499624, closed_empty: 0.00331126273987, off_command: 6.49267203897e-05}
              4: {idle: 0.019688269073, holding: 0.97084763566, weak: 6.48225703185e-05, empty: 0.00602849903962, closed_empty: 0.00330595108624, off_command: 6.48225703185e-05}
              8: {idle: 0.0266370699223, holding: 0.96396591971, weak: 6.43630847106e-05, empty: 0.00598576687808, closed_empty: 0.00328251732024, off_command: 6.43630847106e-05}
              16: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
              32: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
            empty:
              1: {idle: 0.000299272393992, holding: 0.241122334631, weak: 0.00373423950964, empty: 0.747375674446, closed_empty: 0.00373423950964, off_command: 0.00373423950964}
              2: {idle: 0.000244233792798, holding: 0.0152735825638, weak: 0.00305471651276, empty: 0.975318034105, closed_empty: 0.00305471651276, off_command: 0.00305471651276}
              4: {idle: 0.000514072741293, holding: 0.00883616682593, weak: 0.00176723336519, empty: 0.985348060337, closed_empty: 0.00176723336519, off_command: 0.00176723336519}
              8: {idle: 0.000370610580932, holding: 0.0111959638082, weak: 0.00223919276163, empty: 0.981715847326, closed_empty: 0.00223919276163, off_command: 0.00223919276163}
              16: {idle: 0.000473354108319, holding: 0.0561531823535, weak: 0.0112306364707, empty: 0.909681554126, closed_empty: 0.0112306364707, off_command: 0.0112306364707}
              32: {idle: 0.000590231665929, holding: 0.0561466161985, weak: 0.0112293232397, empty: 0.909575182416, closed_empty: 0.0112293232397, off_command: 0.0112293232397}
            closed_empty:
              1: {idle: 0.136072161423, holding: 0.00145477469481, weak: 0.00145477469481, empty: 0.00145477469481, closed_empty: 0.858108739798, off_command: 0.00145477469481}
              2: {idle: 0.198585696581, holding: 0.00194355193893, weak: 0.00194355193893, empty: 0.00194355193893, closed_empty: 0.793640095663, off_command: 0.00194355193893}
              4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
              8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
              16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
              32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
            off_command:
              1: {idle: 0.302745098039, holding: 0.690523485199, weak: 4.61055942578e-05, empty: 0.00428782026598, closed_empty: 0.00235138530715, off_command: 4.61055942578e-05}
              2: {idle: 0.0720288115246, holding: 0.919012397659, weak: 6.13615809347e-05, empty: 0.00570662702693, closed_empty: 0.00312944062767, off_command: 6.13615809347e-05}
              4: {idle: 0.0551470588235, holding: 0.935731171064, weak: 6.24778774831e-05, empty: 0.00581044260593, closed_empty: 0.00318637175164, off_command: 6.24778774831e-05}
              8: {idle: 0.0352941176471, holding: 0.955392448588, weak: 6.3790642224e-05, empty: 0.00593252972683, closed_empty: 0.00325332275342, off_command: 6.3790642224e-05}
              16: {idle: 0.0180072028812, holding: 0.972512472555, weak: 6.49337298895e-05, empty: 0.00603883687972, closed_empty: 0.00331162022436, off_command: 6.49337298895e-05}
              32: {idle: 0.136165577342, holding: 0.855494819027, weak: 5.71205728135e-05, empty: 0.00531221327165, closed_empty: 0.00291314921349, off_command: 5.71205728135e-05}
          failure:
            idle:
              1: {idle: 0.872441165998, holding: 0.0307900633798, weak: 0.00439858048282, empty: 0.0703772877252, closed_empty: 0.00439858048282, off_command: 0.0175943219313}
              2: {idle: 0.993209543904, holding: 2.99563006944e-06, weak: 4.27947152778e-07, empty: 6.84715444444e-06, closed_empty: 4.27947152778e-07, off_command: 0.00677975741716}
              4: {idle: 0.997668139227, holding: 0.000562862945134, weak: 8.0408992162e-05, empty: 0.00128654387459, closed_empty: 8.0408992162e-05, off_command: 0.000321635968648}
              8: {idle: 0.998800006694, holding: 2.54247033485e-08, weak: 3.63210047836e-09, empty: 5.81136076537e-08, closed_empty: 3.63210047836e-09, off_command: 0.00119990250382}
              16: {idle: 0.995986146687, holding: 1.81133635208e-08, weak: 2.58762336012e-09, empty: 0.00401381967423, closed_empty: 2.58762336012e-09, off_command: 1.03504934405e-08}
              32: {idle: 0.837707407355, holding: 0.0748958195249, weak: 1.32412101203e-06, empty: 0.0873888283937, closed_empty: 1.32412101203e-06, off_command: 5.29648404813e-06}
            holding:
              1: {idle: 0.0141865999437, holding: 0.910571833098, weak: 0.0452058265393, empty: 0.0288464880751, closed_empty: 0.000594626171948, off_command: 0.000594626171948}
              2: {idle: 0.0201159452343, holding: 0.914741736265, weak: 0.0307509526119, empty: 0.0335823851605, closed_empty: 0.000404490364079, off_command: 0.000404490364079}
              4: {idle: 0.00941238699552, holding: 0.850049173971, weak: 0.0298324397858, empty: 0.109268705932, closed_empty: 0.000718646657922, off_command: 0.000718646657922}
              8: {idle: 0.00360140379702, holding: 0.875031748564, weak: 0.0190418956389, empty: 0.101407534936, closed_empty: 0.000458708532044, off_command: 0.000458708532044}
              16: {idle: 0.00381383406264, holding: 0.982892330084, weak: 0.00404595004245, empty: 0.0080919000849, closed_empty: 0.000577992863207, off_command: 0.000577992863207}
              32: {idle: 0.0178131805903, holding: 0.954844924877, weak: 0.0083214461622, empty: 0.0166428923244, closed_empty: 0.00118877802317, off_command: 0.00118877802317}
            weak:
              1: {idle: 0.0188679245283, holding: 0.0346425753594, weak: 0.78065798251, empty: 0.151974487459, closed_empty: 0.00692851507187, off_command: 0.00692851507187}
              2: {idle: 0.0181132075472, holding: 0.137425536213, weak: 0.739643714883, empty: 0.0916885329024, closed_empty: 0.00656450422745, off_command: 0.00656450422745}
              4: {idle: 0.019688269073, holding: 0.0951209700278, weak: 0.709619696261, empty: 0.16090018922, closed_empty: 0.0073354377088, off_command: 0.0073354377088}
              8: {idle: 0.0266370699223, holding: 0.147045766639, weak: 0.735599412246, empty: 0.0680383133946, closed_empty: 0.0113397188991, off_command: 0.0113397188991}
              16: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
              32: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
            empty:
              1: {idle: 0.000299272393992, holding: 7.83589770289e-05, weak: 0.0111699154575, empty: 0.988139017263, closed_empty: 0.000235076931087, off_command: 7.83589770289e-05}
              2: {idle: 0.000244233792798, holding: 6.38965557606e-05, weak: 0.00910832623056, empty: 0.985933535472, closed_empty: 0.00458611139316, off_command: 6.38965557606e-05}
              4: {idle: 0.000514072741293, holding: 0.000264349507835, weak: 0.00132174753917, empty: 0.978662059129, closed_empty: 0.0189734215753, off_command: 0.000264349507835}
              8: {idle: 0.000370610580932, holding: 0.000146853537944, weak: 0.000734267689718, empty: 0.99816085404, closed_empty: 0.000440560613831, off_command: 0.000146853537944}
              16: {idle: 0.000473354108319, holding: 0.000153022671536, weak: 0.000765113357682, empty: 0.997996419176, closed_empty: 0.000459068014609, off_command: 0.000153022671536}
              32: {idle: 0.000590231665929, holding: 0.00019381906086, weak: 0.000969095304301, empty: 0.997471577725, closed_empty: 0.000581457182581, off_command: 0.00019381906086}
            closed_empty:
              1: {idle: 0.136072161423, holding: 0.0074825940548, weak: 0.0074825940548, empty: 0.0074825940548, closed_empty: 0.833997462358, off_command: 0.0074825940548}
              2: {idle: 0.198585696581, holding: 0.00549227392406, weak: 0.00549227392406, empty: 0.00549227392406, closed_empty: 0.779445207723, off_command: 0.00549227392406}
              4: {idle: 0.0418604651163, holding: 0.00463242321459, weak: 0.00463242321459, empty: 0.00463242321459, closed_empty: 0.939609842025, off_command: 0.00463242321459}
              8: {idle: 0.0299003322259, holding: 0.00295162170722, weak: 0.00295162170722, empty: 0.00295162170722, closed_empty: 0.958293180945, off_command: 0.00295162170722}
              16: {idle: 0.0214669051878, holding: 0.00197210347865, weak: 0.00197210347865, empty: 0.00197210347865, closed_empty: 0.970644680898, off_command: 0.00197210347865}
              32: {idle: 0.0239202657807, holding: 0.00224246528706, weak: 0.00224246528706, empty: 0.00224246528706, closed_empty: 0.967109873071, off_command: 0.00224246528706}
            off_command:
              1: {idle: 0.302745098039, holding: 0.0118485755139, weak: 0.0118485755139, empty: 0.0118485755139, closed_empty: 0.0118485755139, off_command: 0.649860599905}
              2: {idle: 0.0720288115246, holding: 0.0121166011443, weak: 0.0121166011443, empty: 0.0121166011443, closed_empty: 0.0121166011443, off_command: 0.879504783898}
              4: {idle: 0.0551470588235, holding: 0.00770595822757, weak: 0.00770595822757, empty: 0.00770595822757, closed_empty: 0.00770595822757, off_command: 0.914029108266}
              8: {idle: 0.0352941176471, holding: 0.00392868581189, weak: 0.00392868581189, empty: 0.00392868581189, closed_empty: 0.00392868581189, off_command: 0.948991139105}
              16: {idle: 0.0180072028812, holding: 0.00159993639948, weak: 0.00159993639948, empty: 0.00159993639948, closed_empty: 0.00159993639948, off_command: 0.975593051521}
              32: {idle: 0.136165577342, holding: 0.0056218881827, weak: 0.0056218881827, empty: 0.0056218881827, closed_empty: 0.0056218881827, off_command: 0.841346869927}
        detection:
          success: {effect: 0.0287846481876, pose: 0.0799573560768, held: 0.509061833689, grip: 0.00319829424307, still: 0.246268656716, seen: 0.132729211087}
          failure: {effect: 0.0442857142857, pose: 0.00428571428571, held: 0.664285714286, grip: 0.278571428571, still: 0.00428571428571, seen: 0.00428571428571}
      put-down:
        onset: 0.00328552473621
        evidence_weight: 1
        cpt:
          success: {idle: 0.585882006914, holding: 0.413788669988, weak: 6.36706013826e-08, empty: 0.000325948556154, closed_empty: 3.24720067051e-06, off_command: 6.36706013826e-08}
          failure: {idle: 0.585882006914, holding: 0.101375273705, weak: 0.0228094365837, empty: 0.227587489468, closed_empty: 0.0420707385877, off_command: 0.0202750547411}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.986388287958, holding: 0.0119623700524, weak: 1.78485556122e-07, empty: 1.78485556122e-07, closed_empty: 0.00164880653339, off_command: 1.78485556122e-07}
              2: {idle: 0.999602600651, holding: 0.000205936511601, weak: 8.223678489e-08, empty: 8.223678489e-08, closed_empty: 0.000191216127105, off_command: 8.223678489e-08}
              4: {idle: 0.999926361462, holding: 3.04771340386e-06, weak: 1.52385670193e-08, empty: 1.52385670193e-08, closed_empty: 7.05451089555e-05, off_command: 1.52385670193e-08}
              8: {idle: 0.999980441233, holding: 1.74631846039e-05, weak: 8.73159230197e-08, empty: 8.73159230197e-08, closed_empty: 1.83363438341e-06, off_command: 8.73159230197e-08}
              16: {idle: 0.999967337694, holding: 3.25955627866e-05, weak: 2.78096627269e-09, empty: 2.78096627269e-09, closed_empty: 5.84002917264e-08, off_command: 2.78096627269e-09}
              32: {idle: 0.997459676706, holding: 0.00235369888867, weak: 6.22528194595e-09, empty: 6.22528194595e-09, closed_empty: 0.000186605729821, off_command: 6.22528194595e-09}
            holding:
              1: {idle: 0.00130820312962, holding: 0.998690995433, weak: 1.0017965159e-07, empty: 5.0089825795e-07, closed_empty: 1.0017965159e-07, off_command: 1.0017965159e-07}
              2: {idle: 0.000988203050279, holding: 0.999011577998, weak: 2.73690223101e-08, empty: 1.36845111551e-07, closed_empty: 2.73690223101e-08, off_command: 2.73690223101e-08}
              4: {idle: 0.000244499311979, holding: 0.99973732949, weak: 7.40023892315e-09, empty: 1.8148997365e-05, closed_empty: 7.40023892315e-09, off_command: 7.40023892315e-09}
              8: {idle: 0.00263051302152, holding: 0.994773722162, weak: 2.07285801305e-09, empty: 0.00259575859745, closed_empty: 2.07285801305e-09, off_command: 2.07285801305e-09}
              16: {idle: 0.078722003791, holding: 0.921277989308, weak: 8.62633859534e-10, empty: 4.31316929767e-09, closed_empty: 8.62633859534e-10, off_command: 8.62633859534e-10}
              32: {idle: 0.0178131805903, holding: 0.981651704861, weak: 1.0914076317e-07, empty: 0.000534787126314, closed_empty: 1.0914076317e-07, off_command: 1.0914076317e-07}
            weak:
              1: {idle: 0.0188679245283, holding: 0.97166006046, weak: 6.48768151472e-05, empty: 0.00603354380869, closed_empty: 0.00330871757251, off_command: 6.48768151472e-05}
              2: {idle: 0.0181132075472, holding: 0.972407491276, weak: 6.49267203897e-05, empty: 0.00603818499624, closed_empty: 0.00331126273987, off_command: 6.49267203897e-05}
              4: {idle: 0.019688269073, holding: 0.97084763566, weak: 6.48225703185e-05, empty: 0.00602849903962, closed_empty: 0.00330595108624, off_command: 6.48225703185e-05}
              8: {idle: 0.0266370699223, holding: 0.96396591971, weak: 6.43630847106e-05, empty: 0.00598576687808, closed_empty: 0.00328251732024, off_command: 6.43630847106e-05}
              16: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
              32: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
            empty:
              1: {idle: 0.000621565741368, holding: 0.349440566949, weak: 0.00319943684845, empty: 0.640339556764, closed_empty: 0.00319943684845, off_command: 0.00319943684845}
              2: {idle: 0.000549526033796, holding: 0.0152689185184, weak: 0.00305378370369, empty: 0.975020204337, closed_empty: 0.00305378370369, off_command: 0.00305378370369}
              4: {idle: 0.000514072741293, holding: 0.00883616682593, weak: 0.00176723336519, empty: 0.985348060337, closed_empty: 0.00176723336519, off_command: 0.00176723336519}
              8: {idle: 0.000370610580932, holding: 0.0111959638082, weak: 0.00223919276163, empty: 0.981715847326, closed_empty: 0.00223919276163, off_command: 0.00223919276163}
              16: {idle: 0.000473354108319, holding: 0.0561531823535, weak: 0.0112306364707, empty: 0.909681554126, closed_empty: 0.0112306364707, off_command: 0.0112306364707}
              32: {idle: 0.000590231665929, holding: 0.0561466161985, weak: 0.0112293232397, empty: 0.909575182416, closed_empty: 0.0112293232397, off_command: 0.0112293232397}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00626493502102, weak: 0.00626493502102, empty: 0.00626493502102, closed_empty: 0.862081162789, off_command: 0.00626493502102}
              2: {idle: 0.14658210007, holding: 0.00732416577805, weak: 0.00732416577805, empty: 0.00732416577805, closed_empty: 0.824121236817, off_command: 0.00732416577805}
              4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
              8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
              16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
              32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
            off_command:
              1: {idle: 0.211764705882, holding: 0.780625537261, weak: 5.21216223049e-05, empty: 0.00484731087436, closed_empty: 0.00265820273755, off_command: 5.21216223049e-05}
              2: {idle: 0.0840336134454, holding: 0.907123492126, weak: 6.05677700559e-05, empty: 0.00563280261519, closed_empty: 0.00308895627285, off_command: 6.05677700559e-05}
              4: {idle: 0.0735294117647, holding: 0.917526284467, weak: 6.12623545748e-05, empty: 0.00569739897546, closed_empty: 0.00312438008332, off_command: 6.12623545748e-05}
              8: {idle: 0.0588235294118, holding: 0.932090193745, weak: 6.22347729014e-05, empty: 0.00578783387983, closed_empty: 0.00317397341797, off_command: 6.22347729014e-05}
              16: {idle: 0.0420168067227, holding: 0.94873466149, weak: 6.33461081318e-05, empty: 0.00589118805626, closed_empty: 0.00323065151472, off_command: 6.33461081318e-05}
              32: {idle: 0.12091503268, holding: 0.870598132352, weak: 5.81290066336e-05, empty: 0.00540599761693, closed_empty: 0.00296457933831, off_command: 5.81290066336e-05}
          failure:
            idle:
              1: {idle: 0.986388287958, holding: 0.00328558566542, weak: 0.000469369380774, empty: 0.00750991009239, closed_empty: 0.000469369380774, off_command: 0.0018774775231}
              2: {idle: 0.999602600651, holding: 8.49895539988e-06, weak: 1.2141364857e-06, empty: 1.94261837711e-05, closed_empty: 1.2141364857e-06, off_command: 0.000367045936918}
              4: {idle: 0.999926361462, holding: 1.77748195318e-05, weak: 2.53925993311e-06, empty: 4.06281589298e-05, closed_empty: 2.53925993311e-06, off_command: 1.01570397325e-05}
              8: {idle: 0.999980441233, holding: 2.1884090374e-07, weak: 3.12629862486e-08, empty: 5.00207779978e-07, closed_empty: 3.12629862486e-08, off_command: 1.87771921003e-05}
              16: {idle: 0.999967337694, holding: 9.46544505979e-08, weak: 1.35220643711e-08, empty: 3.24865191406e-05, closed_empty: 1.35220643711e-08, off_command: 5.40882574845e-08}
              32: {idle: 0.997459676706, holding: 0.0011683056771, weak: 6.50192334254e-07, empty: 0.00136811646323, closed_empty: 6.50192334254e-07, off_command: 2.60076933702e-06}
            holding:
              1: {idle: 0.00130820312962, holding: 0.845740924032, weak: 0.0918942933553, empty: 0.0586390702344, closed_empty: 0.00120875462446, off_command: 0.00120875462446}
              2: {idle: 0.000988203050279, holding: 0.865587975458, weak: 0.0629837823775, empty: 0.068783093173, closed_empty: 0.000828472970787, off_command: 0.000828472970787}
              4: {idle: 0.000244499311979, holding: 0.857916378497, weak: 0.0301085389957, empty: 0.110279987731, closed_empty: 0.000725297732251, off_command: 0.000725297732251}
              8: {idle: 0.00263051302152, holding: 0.875884379485, weak: 0.0190604500617, empty: 0.101506346437, closed_empty: 0.00045915549763, off_command: 0.00045915549763}
              16: {idle: 0.078722003791, holding: 0.908983789688, weak: 0.0037417150281, empty: 0.00748343005619, closed_empty: 0.0005345307183, off_command: 0.0005345307183}
              32: {idle: 0.0178131805903, holding: 0.954844924877, weak: 0.0083214461622, empty: 0.0166428923244, closed_empty: 0.00118877802317, off_command: 0.00118877802317}
            weak:
              1: {idle: 0.0188679245283, holding: 0.0346425753594, weak: 0.78065798251, empty: 0.151974487459, closed_empty: 0.00692851507187, off_command: 0.00692851507187}
              2: {idle: 0.0181132075472, holding: 0.137425536213, weak: 0.739643714883, empty: 0.0916885329024, closed_empty: 0.00656450422745, off_command: 0.00656450422745}
              4: {idle: 0.019688269073, holding: 0.0951209700278, weak: 0.709619696261, empty: 0.16090018922, closed_empty: 0.0073354377088, off_command: 0.0073354377088}
              8: {idle: 0.0266370699223, holding: 0.147045766639, weak: 0.735599412246, empty: 0.0680383133946, closed_empty: 0.0113397188991, off_command: 0.0113397188991}
              16: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
              32: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
            empty:
              1: {idle: 0.000621565741368, holding: 0.000274299958516, weak: 0.0391009104866, empty: 0.958906023979, closed_empty: 0.000822899875548, off_command: 0.000274299958516}
              2: {idle: 0.000549526033796, holding: 0.00022365745705, weak: 0.0318819231876, empty: 0.951068445542, closed_empty: 0.0160527903223, off_command: 0.00022365745705}
              4: {idle: 0.000514072741293, holding: 0.000264349507835, weak: 0.00132174753917, empty: 0.978662059129, closed_empty: 0.0189734215753, off_command: 0.000264349507835}
              8: {idle: 0.000370610580932, holding: 0.000146853537944, weak: 0.000734267689718, empty: 0.99816085404, closed_empty: 0.000440560613831, off_command: 0.000146853537944}
              16: {idle: 0.000473354108319, holding: 0.000153022671536, weak: 0.000765113357682, empty: 0.997996419176, closed_empty: 0.000459068014609, off_command: 0.000153022671536}
              32: {idle: 0.000590231665929, holding: 0.00019381906086, weak: 0.000969095304301, empty: 0.997471577725, closed_empty: 0.000581457182581, off_command: 0.00019381906086}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00768364549583, weak: 0.00768364549583, empty: 0.00768364549583, closed_empty: 0.856406320889, off_command: 0.00768364549583}
              2: {idle: 0.14658210007, holding: 0.0058486663616, weak: 0.0058486663616, empty: 0.0058486663616, closed_empty: 0.830023234483, off_command: 0.0058486663616}
              4: {idle: 0.0418604651163, holding: 0.00463242321459, weak: 0.00463242321459, empty: 0.00463242321459, closed_empty: 0.939609842025, off_command: 0.00463242321459}
              8: {idle: 0.0299003322259, holding: 0.00295162170722, weak: 0.00295162170722, empty: 0.00295162170722, closed_empty: 0.958293180945, off_command: 0.00295162170722}
              16: {idle: 0.0214669051878, holding: 0.00197210347865, weak: 0.00197210347865, empty: 0.00197210347865, closed_empty: 0.970644680898, off_command: 0.00197210347865}
              32: {idle: 0.0239202657807, holding: 0.00224246528706, weak: 0.00224246528706, empty: 0.00224246528706, closed_empty: 0.967109873071, off_command: 0.00224246528706}
            off_command:
              1: {idle: 0.211764705882, holding: 0.016226817422, weak: 0.016226817422, empty: 0.016226817422, closed_empty: 0.016226817422, off_command: 0.72332802443}
              2: {idle: 0.0840336134454, holding: 0.0163122159433, weak: 0.0163122159433, empty: 0.0163122159433, closed_empty: 0.0163122159433, off_command: 0.850717522781}
              4: {idle: 0.0735294117647, holding: 0.0129931850789, weak: 0.0129931850789, empty: 0.0129931850789, closed_empty: 0.0129931850789, off_command: 0.87449784792}
              8: {idle: 0.0588235294118, holding: 0.00926275516625, weak: 0.00926275516625, empty: 0.00926275516625, closed_empty: 0.00926275516625, off_command: 0.904125449923}
              16: {idle: 0.0420168067227, holding: 0.00590555171412, weak: 0.00590555171412, empty: 0.00590555171412, closed_empty: 0.00590555171412, off_command: 0.934360986421}
              32: {idle: 0.12091503268, holding: 0.0111445248716, weak: 0.0111445248716, empty: 0.0111445248716, closed_empty: 0.0111445248716, off_command: 0.834506867834}
        detection:
          success: {effect: 0.567164179104, pose: 0.186567164179, held: 0.10447761194, grip: 0.00746268656716, still: 0.0746268656716, seen: 0.0597014925373}
          failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
      stack:
        onset: 0.0621806109888
        evidence_weight: 1
        cpt:
          success: {idle: 0.365777936772, holding: 0.633930785733, weak: 2.8560568323e-08, empty: 0.000289763784838, closed_empty: 1.45658898447e-06, off_command: 2.8560568323e-08}
          failure: {idle: 0.365777936772, holding: 0.258127393813, weak: 0.105623354772, empty: 0.255357981806, closed_empty: 0.0101984278489, off_command: 0.00491490498743}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.990085296167, holding: 0.00871333127273, weak: 1.30007997669e-07, empty: 1.30007997669e-07, closed_empty: 0.00120098253667, off_command: 1.30007997669e-07}
              2: {idle: 0.999719171127, holding: 0.000145528468198, weak: 5.81139946556e-08, empty: 5.81139946556e-08, closed_empty: 0.000135126063154, off_command: 5.81139946556e-08}
              4: {idle: 0.999948862126, holding: 2.11646764156e-06, weak: 1.05823382078e-08, empty: 1.05823382078e-08, closed_empty: 4.89896589967e-05, off_command: 1.05823382078e-08}
              8: {idle: 0.999986544678, holding: 1.20136801887e-05, weak: 6.00684009434e-08, empty: 6.00684009434e-08, closed_empty: 1.26143641981e-06, off_command: 6.00684009434e-08}
              16: {idle: 0.999977639783, holding: 2.23145250622e-05, weak: 1.9038156204e-09, empty: 1.9038156204e-09, closed_empty: 3.99801280284e-08, off_command: 1.9038156204e-09}
              32: {idle: 0.997601991736, holding: 0.00222183900695, weak: 5.87652665486e-09, empty: 5.87652665486e-09, closed_empty: 0.00017615162731, off_command: 5.87652665486e-09}
            holding:
              1: {idle: 0.000826233555549, holding: 0.999173268898, weak: 6.21933241403e-08, empty: 3.10966620701e-07, closed_empty: 6.21933241403e-08, off_command: 6.21933241403e-08}
              2: {idle: 0.000609862453886, holding: 0.999390004588, weak: 1.66197818261e-08, empty: 8.30989091307e-08, closed_empty: 1.66197818261e-08, off_command: 1.66197818261e-08}
              4: {idle: 0.000149783362293, holding: 0.999839213398, weak: 4.48108044294e-09, empty: 1.09897961398e-05, closed_empty: 4.48108044294e-09, off_command: 4.48108044294e-09}
              8: {idle: 0.00322919094505, holding: 0.996767640128, weak: 1.29054875465e-09, empty: 3.16505537061e-06, closed_empty: 1.29054875465e-09, off_command: 1.29054875465e-09}
              16: {idle: 0.000115197031241, holding: 0.99988479943, weak: 4.42405445674e-10, empty: 2.21202722837e-09, closed_empty: 4.42405445674e-10, off_command: 4.42405445674e-10}
              32: {idle: 0.0318096347218, holding: 0.967239585423, weak: 3.1080756421e-10, empty: 0.000950778923233, closed_empty: 3.1080756421e-10, off_command: 3.1080756421e-10}
            weak:
              1: {idle: 0.0174165457184, holding: 0.973097427414, weak: 6.49727867673e-05, empty: 0.00604246916936, closed_empty: 0.00331361212513, off_command: 6.49727867673e-05}
              2: {idle: 0.0167198838897, holding: 0.973787363551, weak: 6.50188531449e-05, empty: 0.00604675334248, closed_empty: 0.00331596151039, off_command: 6.50188531449e-05}
              4: {idle: 0.019688269073, holding: 0.97084763566, weak: 6.48225703185e-05, empty: 0.00602849903962, closed_empty: 0.00330595108624, off_command: 6.48225703185e-05}
              8: {idle: 0.0266370699223, holding: 0.96396591971, weak: 6.43630847106e-05, empty: 0.00598576687808, closed_empty: 0.00328251732024, off_command: 6.43630847106e-05}
              16: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
              32: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
            empty:
              1: {idle: 0.000505022164862, holding: 0.430774079541, weak: 0.00279963161097, empty: 0.560322003461, closed_empty: 0.00279963161097, off_command: 0.00279963161097}
              2: {idle: 0.000471022314682, holding: 0.0152701178444, weak: 0.00305402356888, empty: 0.975096789134, closed_empty: 0.00305402356888, off_command: 0.00305402356888}
              4: {idle: 0.000514072741293, holding: 0.00883616682593, weak: 0.00176723336519, empty: 0.985348060337, closed_empty: 0.00176723336519, off_command: 0.00176723336519}
              8: {idle: 0.000370610580932, holding: 0.0111959638082, weak: 0.00223919276163, empty: 0.981715847326, closed_empty: 0.00223919276163, off_command: 0.00223919276163}
              16: {idle: 0.000473354108319, holding: 0.0561531823535, weak: 0.0112306364707, empty: 0.909681554126, closed_empty: 0.0112306364707, off_command: 0.0112306364707}
              32: {idle: 0.000590231665929, holding: 0.0561466161985, weak: 0.0112293232397, empty: 0.909575182416, closed_empty: 0.0112293232397, off_command: 0.0112293232397}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00626493502102, weak: 0.00626493502102, empty: 0.00626493502102, closed_empty: 0.862081162789, off_command: 0.00626493502102}
              2: {idle: 0.14658210007, holding: 0.00732416577805, weak: 0.00732416577805, empty: 0.00732416577805, closed_empty: 0.824121236817, off_command: 0.00732416577805}
              4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
              8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
              16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
              32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
            off_command:
              1: {idle: 0.211764705882, holding: 0.780625537261, weak: 5.21216223049e-05, empty: 0.00484731087436, closed_empty: 0.00265820273755, off_command: 5.21216223049e-05}
              2: {idle: 0.0840336134454, holding: 0.907123492126, weak: 6.05677700559e-05, empty: 0.00563280261519, closed_empty: 0.00308895627285, off_command: 6.05677700559e-05}
              4: {idle: 0.0735294117647, holding: 0.917526284467, weak: 6.12623545748e-05, empty: 0.00569739897546, closed_empty: 0.00312438008332, off_command: 6.12623545748e-05}
              8: {idle: 0.0588235294118, holding: 0.932090193745, weak: 6.22347729014e-05, empty: 0.00578783387983, closed_empty: 0.00317397341797, off_command: 6.22347729014e-05}
              16: {idle: 0.0420168067227, holding: 0.94873466149, weak: 6.33461081318e-05, empty: 0.00589118805626, closed_empty: 0.00323065151472, off_command: 6.33461081318e-05}
              32: {idle: 0.12091503268, holding: 0.870598132352, weak: 5.81290066336e-05, empty: 0.00540599761693, closed_empty: 0.00296457933831, off_command: 5.81290066336e-05}
          failure:
            idle:
              1: {idle: 0.990085296167, holding: 0.00239320437358, weak: 0.000341886339082, empty: 0.00547018142532, closed_empty: 0.000341886339082, off_command: 0.00136754535633}
              2: {idle: 0.999719171127, holding: 6.00592848258e-06, weak: 8.57989783226e-07, empty: 1.37278365316e-05, closed_empty: 8.57989783226e-07, off_command: 0.000259379128755}
              4: {idle: 0.999948862126, holding: 1.23436246749e-05, weak: 1.76337495355e-06, empty: 2.82139992568e-05, closed_empty: 1.76337495355e-06, off_command: 7.0534998142e-06}
              8: {idle: 0.999986544678, holding: 1.50550125269e-07, weak: 2.15071607527e-08, empty: 3.44114572043e-07, closed_empty: 2.15071607527e-08, off_command: 1.29176427925e-05}
              16: {idle: 0.999977639783, holding: 6.47992833847e-08, weak: 9.25704048353e-09, empty: 2.22398751108e-05, closed_empty: 9.25704048353e-09, off_command: 3.70281619341e-08}
              32: {idle: 0.997601991736, holding: 0.00110285437866, weak: 6.13766993399e-07, empty: 0.00129147128322, closed_empty: 6.13766993399e-07, off_command: 2.4550679736e-06}
            holding:
              1: {idle: 0.000826233555549, holding: 0.759081397032, weak: 0.0688406680641, empty: 0.169440675378, closed_empty: 0.000905512984918, off_command: 0.000905512984918}
              2: {idle: 0.000609862453886, holding: 0.885130026456, weak: 0.0539373995652, empty: 0.0589037533118, closed_empty: 0.000709479106646, off_command: 0.000709479106646}
              4: {idle: 0.000149783362293, holding: 0.857997656734, weak: 0.0301113914519, empty: 0.110290435559, closed_empty: 0.000725366446316, off_command: 0.000725366446316}
              8: {idle: 0.00322919094505, holding: 0.69401078362, weak: 0.123632703794, empty: 0.178516012312, closed_empty: 0.000305654664963, off_command: 0.000305654664963}
              16: {idle: 0.000115197031241, holding: 0.989904965373, weak: 0.00303734187702, empty: 0.00607468375404, closed_empty: 0.000433905982432, off_command: 0.000433905982432}
              32: {idle: 0.0318096347218, holding: 0.94123810087, weak: 0.00820286308084, empty: 0.0164057261617, closed_empty: 0.00117183758298, off_command: 0.00117183758298}
            weak:
              1: {idle: 0.0174165457184, holding: 0.0296560887481, weak: 0.810965800833, empty: 0.130099129201, closed_empty: 0.00593121774962, off_command: 0.00593121774962}
              2: {idle: 0.0167198838897, holding: 0.117650420301, weak: 0.775895079264, empty: 0.078494832402, closed_empty: 0.00561989207183, off_command: 0.00561989207183}
              4: {idle: 0.019688269073, holding: 0.0951209700278, weak: 0.709619696261, empty: 0.16090018922, closed_empty: 0.0073354377088, off_command: 0.0073354377088}
              8: {idle: 0.0266370699223, holding: 0.147045766639, weak: 0.735599412246, empty: 0.0680383133946, closed_empty: 0.0113397188991, off_command: 0.0113397188991}
              16: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
              32: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
            empty:
              1: {idle: 0.000505022164862, holding: 0.000205714306294, weak: 0.0293241629335, empty: 0.96914224337, closed_empty: 0.000617142918881, off_command: 0.000205714306294}
              2: {idle: 0.000471022314682, holding: 0.000167733212373, weak: 0.0239100339573, empty: 0.963244593718, closed_empty: 0.0120388835849, off_command: 0.000167733212373}
              4: {idle: 0.000514072741293, holding: 0.000264349507835, weak: 0.00132174753917, empty: 0.978662059129, closed_empty: 0.0189734215753, off_command: 0.000264349507835}
              8: {idle: 0.000370610580932, holding: 0.000146853537944, weak: 0.000734267689718, empty: 0.99816085404, closed_empty: 0.000440560613831, off_command: 0.000146853537944}
              16: {idle: 0.000473354108319, holding: 0.000153022671536, weak: 0.000765113357682, empty: 0.997996419176, closed_empty: 0.000459068014609, off_command: 0.000153022671536}
              32: {idle: 0.000590231665929, holding: 0.00019381906086, weak: 0.000969095304301, empty: 0.997471577725, closed_empty: 0.000581457182581, off_command: 0.00019381906086}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00768364549583, weak: 0.00768364549583, empty: 0.00768364549583, closed_empty: 0.856406320889, off_command: 0.00768364549583}
              2: {idle: 0.14658210007, holding: 0.0058486663616, weak: 0.0058486663616, empty: 0.0058486663616, closed_empty: 0.830023234483, off_command: 0.0058486663616}
              4: {idle: 0.0418604651163, holding: 0.00463242321459, weak: 0.00463242321459, empty: 0.00463242321459, closed_empty: 0.939609842025, off_command: 0.00463242321459}
              8: {idle: 0.0299003322259, holding: 0.00295162170722, weak: 0.00295162170722, empty: 0.00295162170722, closed_empty: 0.958293180945, off_command: 0.00295162170722}
              16: {idle: 0.0214669051878, holding: 0.00197210347865, weak: 0.00197210347865, empty: 0.00197210347865, closed_empty: 0.970644680898, off_command: 0.00197210347865}
              32: {idle: 0.0239202657807, holding: 0.00224246528706, weak: 0.00224246528706, empty: 0.00224246528706, closed_empty: 0.967109873071, off_command: 0.00224246528706}
            off_command:
              1: {idle: 0.211764705882, holding: 0.016226817422, weak: 0.016226817422, empty: 0.016226817422, closed_empty: 0.016226817422, off_command: 0.72332802443}
              2: {idle: 0.0840336134454, holding: 0.0163122159433, weak: 0.0163122159433, empty: 0.0163122159433, closed_empty: 0.0163122159433, off_command: 0.850717522781}
              4: {idle: 0.0735294117647, holding: 0.0129931850789, weak: 0.0129931850789, empty: 0.0129931850789, closed_empty: 0.0129931850789, off_command: 0.87449784792}
              8: {idle: 0.0588235294118, holding: 0.00926275516625, weak: 0.00926275516625, empty: 0.00926275516625, closed_empty: 0.00926275516625, off_command: 0.904125449923}
              16: {idle: 0.0420168067227, holding: 0.00590555171412, weak: 0.00590555171412, empty: 0.00590555171412, closed_empty: 0.00590555171412, off_command: 0.934360986421}
              32: {idle: 0.12091503268, holding: 0.0111445248716, weak: 0.0111445248716, empty: 0.0111445248716, closed_empty: 0.0111445248716, off_command: 0.834506867834}
        detection:
          success: {effect: 0.187064676617, pose: 0.149253731343, held: 0.0835820895522, grip: 0.00597014925373, still: 0.259701492537, seen: 0.314427860697}
          failure: {effect: 0.0218181818182, pose: 0.0109090909091, held: 0.509090909091, grip: 0.436363636364, still: 0.0109090909091, seen: 0.0109090909091}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        idle:
          1: {idle: 0.933075749125, holding: 0.0588149860909, weak: 8.77553984268e-07, empty: 8.77553984268e-07, closed_empty: 0.00810663212251, off_command: 8.77553984268e-07}
          2: {idle: 0.996489639083, holding: 0.00181910585247, weak: 7.26424933196e-07, empty: 7.26424933196e-07, closed_empty: 0.00168907578943, off_command: 7.26424933196e-07}
          4: {idle: 0.998772691032, holding: 5.07952233977e-05, weak: 2.53976116988e-07, empty: 2.53976116988e-07, closed_empty: 0.00117575181592, off_command: 2.53976116988e-07}
          8: {idle: 0.999367599875, holding: 0.000564642968865, weak: 2.82321484432e-06, empty: 2.82321484432e-06, closed_empty: 5.92875117308e-05, off_command: 2.82321484432e-06}
          16: {idle: 0.997920499853, holding: 0.00207525083077, weak: 1.77054852696e-07, empty: 1.77054852696e-07, closed_empty: 3.71815190662e-06, off_command: 1.77054852696e-07}
          32: {idle: 0.928659254151, holding: 0.0660997104568, weak: 1.74826667982e-07, empty: 1.74826667982e-07, closed_empty: 0.00524051091248, off_command: 1.74826667982e-07}
        holding:
          1: {idle: 0.0065410156481, holding: 0.993451767218, weak: 9.02141772331e-07, empty: 4.51070886166e-06, closed_empty: 9.02141772331e-07, off_command: 9.02141772331e-07}
          2: {idle: 0.00889382745251, holding: 0.991102448628, weak: 4.65489962511e-07, empty: 2.32744981255e-06, closed_empty: 4.65489962511e-07, off_command: 4.65489962511e-07}
          4: {idle: 0.00415648830364, holding: 0.995243791057, weak: 2.44236841197e-07, empty: 0.000598987929085, closed_empty: 2.44236841197e-07, off_command: 2.44236841197e-07}
          8: {idle: 0.00259675870296, holding: 0.997075792649, weak: 1.33353795354e-07, empty: 0.000327048586623, closed_empty: 1.33353795354e-07, off_command: 1.33353795354e-07}
          16: {idle: 0.0109245184627, holding: 0.989074814942, weak: 8.33244579323e-08, empty: 4.16622289661e-07, closed_empty: 8.33244579323e-08, off_command: 8.33244579323e-08}
          32: {idle: 0.0178131805903, holding: 0.981651704861, weak: 1.0914076317e-07, empty: 0.000534787126314, closed_empty: 1.0914076317e-07, off_command: 1.0914076317e-07}
        weak:
          1: {idle: 0.0188679245283, holding: 0.97166006046, weak: 6.48768151472e-05, empty: 0.00603354380869, closed_empty: 0.00330871757251, off_command: 6.48768151472e-05}
          2: {idle: 0.0181132075472, holding: 0.972407491276, weak: 6.49267203897e-05, empty: 0.00603818499624, closed_empty: 0.00331126273987, off_command: 6.49267203897e-05}
          4: {idle: 0.019688269073, holding: 0.97084763566, weak: 6.48225703185e-05, empty: 0.00602849903962, closed_empty: 0.00330595108624, off_command: 6.48225703185e-05}
          8: {idle: 0.0266370699223, holding: 0.96396591971, weak: 6.43630847106e-05, empty: 0.00598576687808, closed_empty: 0.00328251732024, off_command: 6.43630847106e-05}
          16: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
          32: {idle: 0.0377358490566, holding: 0.952974290067, weak: 6.36291840867e-05, empty: 0.00591751412006, closed_empty: 0.00324508838842, off_command: 6.36291840867e-05}
        empty:
          1: {idle: 0.000673362886482, holding: 0.241032106055, weak: 0.00373284214796, empty: 0.747096004615, closed_empty: 0.00373284214796, off_command: 0.00373284214796}
          2: {idle: 0.000549526033796, holding: 0.0152689185184, weak: 0.00305378370369, empty: 0.975020204337, closed_empty: 0.00305378370369, off_command: 0.00305378370369}
          4: {idle: 0.000514072741293, holding: 0.00883616682593, weak: 0.00176723336519, empty: 0.985348060337, closed_empty: 0.00176723336519, off_command: 0.00176723336519}
          8: {idle: 0.000370610580932, holding: 0.0111959638082, weak: 0.00223919276163, empty: 0.981715847326, closed_empty: 0.00223919276163, off_command: 0.00223919276163}
          16: {idle: 0.000473354108319, holding: 0.0561531823535, weak: 0.0112306364707, empty: 0.909681554126, closed_empty: 0.0112306364707, off_command: 0.0112306364707}
          32: {idle: 0.000590231665929, holding: 0.0561466161985, weak: 0.0112293232397, empty: 0.909575182416, closed_empty: 0.0112293232397, off_command: 0.0112293232397}
        closed_empty:
          1: {idle: 0.112859097127, holding: 0.00626493502102, weak: 0.00626493502102, empty: 0.00626493502102, closed_empty: 0.862081162789, off_command: 0.00626493502102}
          2: {idle: 0.14658210007, holding: 0.00732416577805, weak: 0.00732416577805, empty: 0.00732416577805, closed_empty: 0.824121236817, off_command: 0.00732416577805}
          4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
          8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
          16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
          32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
        off_command:
          1: {idle: 0.211764705882, holding: 0.780625537261, weak: 5.21216223049e-05, empty: 0.00484731087436, closed_empty: 0.00265820273755, off_command: 5.21216223049e-05}
          2: {idle: 0.0840336134454, holding: 0.907123492126, weak: 6.05677700559e-05, empty: 0.00563280261519, closed_empty: 0.00308895627285, off_command: 6.05677700559e-05}
          4: {idle: 0.0735294117647, holding: 0.917526284467, weak: 6.12623545748e-05, empty: 0.00569739897546, closed_empty: 0.00312438008332, off_command: 6.12623545748e-05}
          8: {idle: 0.0588235294118, holding: 0.932090193745, weak: 6.22347729014e-05, empty: 0.00578783387983, closed_empty: 0.00317397341797, off_command: 6.22347729014e-05}
          16: {idle: 0.0420168067227, holding: 0.94873466149, weak: 6.33461081318e-05, empty: 0.00589118805626, closed_empty: 0.00323065151472, off_command: 6.33461081318e-05}
          32: {idle: 0.12091503268, holding: 0.870598132352, weak: 5.81290066336e-05, empty: 0.00540599761693, closed_empty: 0.00296457933831, off_command: 5.81290066336e-05}
      failure:
        idle:
          1: {idle: 0.933075749125, holding: 0.0161541295216, weak: 0.00230773278881, empty: 0.0369237246209, closed_empty: 0.00230773278881, off_command: 0.00923093115523}
          2: {idle: 0.996489639083, holding: 7.50741060322e-05, weak: 1.07248722903e-05, empty: 0.000171597956645, closed_empty: 1.07248722903e-05, off_command: 0.00324223910944}
          4: {idle: 0.998772691032, holding: 0.000296246992197, weak: 4.23209988852e-05, empty: 0.000677135982164, closed_empty: 4.23209988852e-05, off_command: 0.000169283995541}
          8: {idle: 0.999367599875, holding: 7.07585588762e-06, weak: 1.01083655537e-06, empty: 1.6173384886e-05, closed_empty: 1.01083655537e-06, off_command: 0.000607129211245}
          16: {idle: 0.997920499853, holding: 6.02633335474e-06, weak: 8.60904764963e-07, empty: 0.00206830838529, closed_empty: 8.60904764963e-07, off_command: 3.44361905985e-06}
          32: {idle: 0.928659254151, holding: 0.0328099177652, weak: 1.82595680536e-05, empty: 0.0384212706758, closed_empty: 1.82595680536e-05, off_command: 7.30382722145e-05}
        holding:
          1: {idle: 0.0065410156481, holding: 0.841309523165, weak: 0.0914127978527, empty: 0.0583318210293, closed_empty: 0.00120242115266, off_command: 0.00120242115266}
          2: {idle: 0.00889382745251, holding: 0.858738193061, weak: 0.0624853637117, empty: 0.0682387819831, closed_empty: 0.00082191689592, off_command: 0.00082191689592}
          4: {idle: 0.00415648830364, holding: 0.854559398289, weak: 0.0299907259173, empty: 0.109848468127, closed_empty: 0.000722459681606, off_command: 0.000722459681606}
          8: {idle: 0.00259675870296, holding: 0.875914022341, weak: 0.0190610951311, empty: 0.101509781751, closed_empty: 0.000459171036988, off_command: 0.000459171036988}
          16: {idle: 0.0109245184627, holding: 0.97587653585, weak: 0.00401707042654, empty: 0.00803414085307, closed_empty: 0.000573867203791, off_command: 0.000573867203791}
          32: {idle: 0.0178131805903, holding: 0.954844924877, weak: 0.0083214461622, empty: 0.0166428923244, closed_empty: 0.00118877802317, off_command: 0.00118877802317}
        weak:
          1: {idle: 0.0188679245283, holding: 0.0346425753594, weak: 0.78065798251, empty: 0.151974487459, closed_empty: 0.00692851507187, off_command: 0.00692851507187}
          2: {idle: 0.0181132075472, holding: 0.137425536213, weak: 0.739643714883, empty: 0.0916885329024, closed_empty: 0.00656450422745, off_command: 0.00656450422745}
          4: {idle: 0.019688269073, holding: 0.0951209700278, weak: 0.709619696261, empty: 0.16090018922, closed_empty: 0.0073354377088, off_command: 0.0073354377088}
          8: {idle: 0.0266370699223, holding: 0.147045766639, weak: 0.735599412246, empty: 0.0680383133946, closed_empty: 0.0113397188991, off_command: 0.0113397188991}
          16: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
          32: {idle: 0.0377358490566, holding: 0.10459392945, weak: 0.690319934372, empty: 0.12551271534, closed_empty: 0.0209187858901, off_command: 0.0209187858901}
        empty:
          1: {idle: 0.000673362886482, holding: 0.000274285741725, weak: 0.0390988839114, empty: 0.958856324494, closed_empty: 0.000822857225174, off_command: 0.000274285741725}
          2: {idle: 0.000549526033796, holding: 0.00022365745705, weak: 0.0318819231876, empty: 0.951068445542, closed_empty: 0.0160527903223, off_command: 0.00022365745705}
          4: {idle: 0.000514072741293, holding: 0.000264349507835, weak: 0.00132174753917, empty: 0.978662059129, closed_empty: 0.0189734215753, off_command: 0.000264349507835}
          8: {idle: 0.000370610580932, holding: 0.000146853537944, weak: 0.000734267689718, empty: 0.99816085404, closed_empty: 0.000440560613831, off_command: 0.000146853537944}
          16: {idle: 0.000473354108319, holding: 0.000153022671536, weak: 0.000765113357682, empty: 0.997996419176, closed_empty: 0.000459068014609, off_command: 0.000153022671536}
          32: {idle: 0.000590231665929, holding: 0.00019381906086, weak: 0.000969095304301, empty: 0.997471577725, closed_empty: 0.000581457182581, off_command: 0.00019381906086}
        closed_empty:
          1: {idle: 0.112859097127, holding: 0.00768364549583, weak: 0.00768364549583, empty: 0.00768364549583, closed_empty: 0.856406320889, off_command: 0.00768364549583}
          2: {idle: 0.14658210007, holding: 0.0058486663616, weak: 0.0058486663616, empty: 0.0058486663616, closed_empty: 0.830023234483, off_command: 0.0058486663616}
          4: {idle: 0.0418604651163, holding: 0.00463242321459, weak: 0.00463242321459, empty: 0.00463242321459, closed_empty: 0.939609842025, off_command: 0.00463242321459}
          8: {idle: 0.0299003322259, holding: 0.00295162170722, weak: 0.00295162170722, empty: 0.00295162170722, closed_empty: 0.958293180945, off_command: 0.00295162170722}
          16: {idle: 0.0214669051878, holding: 0.00197210347865, weak: 0.00197210347865, empty: 0.00197210347865, closed_empty: 0.970644680898, off_command: 0.00197210347865}
          32: {idle: 0.0239202657807, holding: 0.00224246528706, weak: 0.00224246528706, empty: 0.00224246528706, closed_empty: 0.967109873071, off_command: 0.00224246528706}
        off_command:
          1: {idle: 0.211764705882, holding: 0.016226817422, weak: 0.016226817422, empty: 0.016226817422, closed_empty: 0.016226817422, off_command: 0.72332802443}
          2: {idle: 0.0840336134454, holding: 0.0163122159433, weak: 0.0163122159433, empty: 0.0163122159433, closed_empty: 0.0163122159433, off_command: 0.850717522781}
          4: {idle: 0.0735294117647, holding: 0.0129931850789, weak: 0.0129931850789, empty: 0.0129931850789, closed_empty: 0.0129931850789, off_command: 0.87449784792}
          8: {idle: 0.0588235294118, holding: 0.00926275516625, weak: 0.00926275516625, empty: 0.00926275516625, closed_empty: 0.00926275516625, off_command: 0.904125449923}
          16: {idle: 0.0420168067227, holding: 0.00590555171412, weak: 0.00590555171412, empty: 0.00590555171412, closed_empty: 0.00590555171412, off_command: 0.934360986421}
          32: {idle: 0.12091503268, holding: 0.0111445248716, weak: 0.0111445248716, empty: 0.0111445248716, closed_empty: 0.0111445248716, off_command: 0.834506867834}
  localization:
    prior: 0.119834710744
    onset: 0.0567765567766
    recovery: 0.0166666666667
    tick_onset: 0.167701863354
    evidence_weight: 1
    cpt:
      success: {no_reference: 0.00961687606639, consistent: 0.979670340177, common_shift: 0.000109874705193, partial_shift: 0.0106029090511}
      failure: {no_reference: 0.00961687606639, consistent: 0.00263516573996, common_shift: 0.975889712364, partial_shift: 0.0118582458298}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0338983050847, pose: 0.00847457627119, held: 0.364406779661, grip: 0.127118644068, still: 0.169491525424, seen: 0.296610169492}
      failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
    by_action:  # the emissions within these actions
      move-to-loc:
        onset: 0.267928367928
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.000637879302374, consistent: 0.999348572984, common_shift: 1.38950907518e-07, partial_shift: 1.34087625755e-05}
          failure: {no_reference: 0.000637879302374, consistent: 0.0323641426793, common_shift: 0.837484749784, partial_shift: 0.129513228235}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.601801801802, consistent: 0.39773313316, common_shift: 0.000232532518982, partial_shift: 0.000232532518982}
              2: {no_reference: 0.876876876877, consistent: 0.122380298851, common_shift: 0.000371412136118, partial_shift: 0.000371412136118}
              4: {no_reference: 0.923723723724, consistent: 0.0756730037007, common_shift: 0.000301636287795, partial_shift: 0.000301636287795}
              8: {no_reference: 0.993993993994, consistent: 0.00529941706412, common_shift: 0.000353294470942, partial_shift: 0.000353294470942}
              16: {no_reference: 0.996512641674, consistent: 0.00307708087594, common_shift: 0.000205138725063, partial_shift: 0.000205138725063}
              32: {no_reference: 0.99580162687, consistent: 0.00370444687978, common_shift: 0.000246963125318, partial_shift: 0.000246963125318}
            consistent:
              1: {no_reference: 3.62806394407e-07, consistent: 0.999405984784, common_shift: 1.23581136391e-08, partial_shift: 0.000593640051507}
              2: {no_reference: 2.8165475871e-05, consistent: 0.999896148424, common_shift: 3.46429387936e-09, partial_shift: 7.56826357973e-05}
              4: {no_reference: 3.24327634822e-08, consistent: 0.999967338882, common_shift: 1.06708236502e-09, partial_shift: 3.26276178712e-05}
              8: {no_reference: 0.00221572477009, consistent: 0.997760640139, common_shift: 1.68798603213e-06, partial_shift: 2.19471046964e-05}
              16: {no_reference: 0.00131251228447, consistent: 0.998684742146, common_shift: 1.25669856554e-10, partial_shift: 2.74544432877e-06}
              32: {no_reference: 4.07701235986e-07, consistent: 0.999999387477, common_shift: 4.66830471914e-11, partial_shift: 2.04775023618e-07}
            common_shift:
              1: {no_reference: 1.35749706388e-05, consistent: 0.266612623483, common_shift: 0.600067489804, partial_shift: 0.133306311742}
              2: {no_reference: 9.94455908311e-06, consistent: 0.388920033379, common_shift: 0.49999502772, partial_shift: 0.111074994342}
              4: {no_reference: 3.02314596127e-05, consistent: 0.33332325618, common_shift: 0.49998488427, partial_shift: 0.16666162809}
              8: {no_reference: 1.63590149419e-05, consistent: 0.333327880328, common_shift: 0.499991820493, partial_shift: 0.166663940164}
              16: {no_reference: 1.16096235072e-05, consistent: 0.333329463459, common_shift: 0.499994195188, partial_shift: 0.166664731729}
              32: {no_reference: 1.5978572734e-05, consistent: 0.333328007142, common_shift: 0.499992010714, partial_shift: 0.166664003571}
            partial_shift:
              1: {no_reference: 0.000408121620243, consistent: 0.309576163181, common_shift: 0.000194165172898, partial_shift: 0.689821550026}
              2: {no_reference: 0.000329828901257, consistent: 0.131023458383, common_shift: 0.000194180380824, partial_shift: 0.868452532335}
              4: {no_reference: 0.000408121620243, consistent: 0.0667179152608, common_shift: 0.000167272406063, partial_shift: 0.932706690713}
              8: {no_reference: 0.000434452047355, consistent: 0.0262539521899, common_shift: 0.000122151781522, partial_shift: 0.973189443981}
              16: {no_reference: 0.000348310693138, consistent: 0.00300919727762, common_shift: 9.70708799231e-05, partial_shift: 0.996545421149}
              32: {no_reference: 0.003108003108, consistent: 0.0374216712154, common_shift: 0.00120715068437, partial_shift: 0.958263174992}
          failure:
            no_reference:
              1: {no_reference: 0.601801801802, consistent: 0.00105950740097, common_shift: 0.392370907493, partial_shift: 0.00476778330437}
              2: {no_reference: 0.876876876877, consistent: 0.0003276003276, common_shift: 0.121321321321, partial_shift: 0.0014742014742}
              4: {no_reference: 0.923723723724, consistent: 0.000202952398074, common_shift: 0.0751600380869, partial_shift: 0.000913285791335}
              8: {no_reference: 0.993993993994, consistent: 1.59805037854e-05, common_shift: 0.00591811323519, partial_shift: 7.19122670342e-05}
              16: {no_reference: 0.996512641674, consistent: 9.27900219796e-06, common_shift: 0.00343632381398, partial_shift: 4.17555098908e-05}
              32: {no_reference: 0.99580162687, consistent: 1.11708375975e-05, common_shift: 0.00413693352363, partial_shift: 5.0268769189e-05}
            consistent:
              1: {no_reference: 3.62806394407e-07, consistent: 0.290678844843, common_shift: 0.688509060772, partial_shift: 0.0208117315792}
              2: {no_reference: 2.8165475871e-05, consistent: 0.116329912086, common_shift: 0.858239610967, partial_shift: 0.0254023114714}
              4: {no_reference: 3.24327634822e-08, consistent: 0.0158071966078, common_shift: 0.861241150159, partial_shift: 0.1229516208}
              8: {no_reference: 0.00221572477009, consistent: 0.00558731414854, common_shift: 0.986609646933, partial_shift: 0.00558731414854}
              16: {no_reference: 0.00131251228447, consistent: 0.0818596301406, common_shift: 0.834968227434, partial_shift: 0.0818596301406}
              32: {no_reference: 4.07701235986e-07, consistent: 0.0819671796966, common_shift: 0.836065232906, partial_shift: 0.0819671796966}
            common_shift:
              1: {no_reference: 1.35749706388e-05, consistent: 2.00505611038e-06, common_shift: 0.930125603416, partial_shift: 0.0698588165574}
              2: {no_reference: 9.94455908311e-06, consistent: 1.47111578335e-06, common_shift: 0.998422585747, partial_shift: 0.001565998578}
              4: {no_reference: 3.02314596127e-05, consistent: 7.70249384759e-06, common_shift: 0.999892743602, partial_shift: 6.93224446283e-05}
              8: {no_reference: 1.63590149419e-05, consistent: 4.13717532641e-06, common_shift: 0.993392104001, partial_shift: 0.00658739980848}
              16: {no_reference: 1.16096235072e-05, consistent: 2.92864100753e-06, common_shift: 0.999959103966, partial_shift: 2.63577690678e-05}
              32: {no_reference: 1.5978572734e-05, consistent: 4.04014211875e-06, common_shift: 0.999943620006, partial_shift: 3.63612790687e-05}
            partial_shift:
              1: {no_reference: 0.000408121620243, consistent: 0.0101587876694, common_shift: 0.234554546772, partial_shift: 0.754878543939}
              2: {no_reference: 0.000329828901257, consistent: 0.136711748499, common_shift: 0.13048562289, partial_shift: 0.732472799709}
              4: {no_reference: 0.000408121620243, consistent: 0.0232578901489, common_shift: 0.577239340016, partial_shift: 0.399094648215}
              8: {no_reference: 0.000434452047355, consistent: 0.0713975391395, common_shift: 0.392686465267, partial_shift: 0.535481543546}
              16: {no_reference: 0.000348310693138, consistent: 0.0714036920933, common_shift: 0.392720306513, partial_shift: 0.5355276907}
              32: {no_reference: 0.003108003108, consistent: 0.0712065712066, common_shift: 0.391636141636, partial_shift: 0.534049284049}
        detection:
          success: {effect: 0.00884303610906, pose: 0.00221075902727, held: 0.616801768607, grip: 0.250552689757, still: 0.0442151805453, seen: 0.0773765659543}
          failure: {effect: 0.003125, pose: 0.98125, held: 0.003125, grip: 0.003125, still: 0.00625, seen: 0.003125}
      move-to-obj:
        onset: 0.132903328556
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.000207134238409, consistent: 0.998679564702, common_shift: 4.43087113002e-08, partial_shift: 0.00111325675092}
          failure: {no_reference: 0.000207134238409, consistent: 0.0186188929027, common_shift: 0.925170874226, partial_shift: 0.0560030986327}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.601801801802, consistent: 0.39773313316, common_shift: 0.000232532518982, partial_shift: 0.000232532518982}
              2: {no_reference: 0.876876876877, consistent: 0.122380298851, common_shift: 0.000371412136118, partial_shift: 0.000371412136118}
              4: {no_reference: 0.923723723724, consistent: 0.0756730037007, common_shift: 0.000301636287795, partial_shift: 0.000301636287795}
              8: {no_reference: 0.993993993994, consistent: 0.00529941706412, common_shift: 0.000353294470942, partial_shift: 0.000353294470942}
              16: {no_reference: 0.996512641674, consistent: 0.00307708087594, common_shift: 0.000205138725063, partial_shift: 0.000205138725063}
              32: {no_reference: 0.99580162687, consistent: 0.00370444687978, common_shift: 0.000246963125318, partial_shift: 0.000246963125318}
            consistent:
              1: {no_reference: 1.2428315933e-07, consistent: 0.99980688622, common_shift: 4.01747906785e-09, partial_shift: 0.000192985479047}
              2: {no_reference: 0.00179161845122, consistent: 0.998184943932, common_shift: 1.07278339347e-09, partial_shift: 2.34365436896e-05}
              4: {no_reference: 9.49861281174e-09, consistent: 0.999990631389, common_shift: 3.06078638487e-10, partial_shift: 9.35880601392e-06}
              8: {no_reference: 3.18106353561e-06, consistent: 0.997838360317, common_shift: 4.00622689015e-07, partial_shift: 0.00215805799692}
              16: {no_reference: 1.92329758398e-06, consistent: 0.999997474384, common_shift: 2.7569226326e-11, partial_shift: 6.02290621958e-07}
              32: {no_reference: 0.000405243382728, consistent: 0.999594645689, common_shift: 2.52827240414e-11, partial_shift: 1.10902580791e-07}
            common_shift:
              1: {no_reference: 1.1538725043e-05, consistent: 0.266613166379, common_shift: 0.600068711706, partial_shift: 0.13330658319}
              2: {no_reference: 8.15963822204e-06, consistent: 0.388920727577, common_shift: 0.499995920181, partial_shift: 0.111075192604}
              4: {no_reference: 3.02314596127e-05, consistent: 0.33332325618, common_shift: 0.49998488427, partial_shift: 0.16666162809}
              8: {no_reference: 1.63590149419e-05, consistent: 0.333327880328, common_shift: 0.499991820493, partial_shift: 0.166663940164}
              16: {no_reference: 1.16096235072e-05, consistent: 0.333329463459, common_shift: 0.499994195188, partial_shift: 0.166664731729}
              32: {no_reference: 1.5978572734e-05, consistent: 0.333328007142, common_shift: 0.499992010714, partial_shift: 0.166664003571}
            partial_shift:
              1: {no_reference: 0.000280583613917, consistent: 0.137564049912, common_shift: 8.62797292312e-05, partial_shift: 0.862069086745}
              2: {no_reference: 0.0003848003848, consistent: 0.253994024131, common_shift: 0.0001294215535, partial_shift: 0.745491753931}
              4: {no_reference: 0.000561167227834, consistent: 0.0667077002079, common_shift: 0.000167246795303, partial_shift: 0.932563885769}
              8: {no_reference: 0.000434452047355, consistent: 0.0262539521899, common_shift: 0.000122151781522, partial_shift: 0.973189443981}
              16: {no_reference: 0.000348310693138, consistent: 0.00300919727762, common_shift: 9.70708799231e-05, partial_shift: 0.996545421149}
              32: {no_reference: 0.003108003108, consistent: 0.0374216712154, common_shift: 0.00120715068437, partial_shift: 0.958263174992}
          failure:
            no_reference:
              1: {no_reference: 0.601801801802, consistent: 0.00105950740097, common_shift: 0.392370907493, partial_shift: 0.00476778330437}
              2: {no_reference: 0.876876876877, consistent: 0.0003276003276, common_shift: 0.121321321321, partial_shift: 0.0014742014742}
              4: {no_reference: 0.923723723724, consistent: 0.000202952398074, common_shift: 0.0751600380869, partial_shift: 0.000913285791335}
              8: {no_reference: 0.993993993994, consistent: 1.59805037854e-05, common_shift: 0.00591811323519, partial_shift: 7.19122670342e-05}
              16: {no_reference: 0.996512641674, consistent: 9.27900219796e-06, common_shift: 0.00343632381398, partial_shift: 4.17555098908e-05}
              32: {no_reference: 0.99580162687, consistent: 1.11708375975e-05, common_shift: 0.00413693352363, partial_shift: 5.0268769189e-05}
            consistent:
              1: {no_reference: 1.2428315933e-07, consistent: 0.339125544881, common_shift: 0.636593961154, partial_shift: 0.0242803696827}
              2: {no_reference: 0.00179161845122, consistent: 0.0232439392713, common_shift: 0.868518797951, partial_shift: 0.106445644326}
              4: {no_reference: 9.49861281174e-09, consistent: 0.0594843284732, common_shift: 0.816744688129, partial_shift: 0.123770973899}
              8: {no_reference: 3.18106353561e-06, consistent: 0.00808928244062, common_shift: 0.983818254055, partial_shift: 0.00808928244062}
              16: {no_reference: 1.92329758398e-06, consistent: 0.0819670554674, common_shift: 0.836063965768, partial_shift: 0.0819670554674}
              32: {no_reference: 0.000405243382728, consistent: 0.081933996444, common_shift: 0.835726763729, partial_shift: 0.081933996444}
            common_shift:
              1: {no_reference: 1.1538725043e-05, consistent: 1.67088135213e-06, common_shift: 0.997326336671, partial_shift: 0.0026604537228}
              2: {no_reference: 8.15963822204e-06, consistent: 1.17689338979e-06, common_shift: 0.998737863794, partial_shift: 0.00125279967472}
              4: {no_reference: 3.02314596127e-05, consistent: 7.70249384759e-06, common_shift: 0.999892743602, partial_shift: 6.93224446283e-05}
              8: {no_reference: 1.63590149419e-05, consistent: 4.13717532641e-06, common_shift: 0.993392104001, partial_shift: 0.00658739980848}
              16: {no_reference: 1.16096235072e-05, consistent: 2.92864100753e-06, common_shift: 0.999959103966, partial_shift: 2.63577690678e-05}
              32: {no_reference: 1.5978572734e-05, consistent: 4.04014211875e-06, common_shift: 0.999943620006, partial_shift: 3.63612790687e-05}
            partial_shift:
              1: {no_reference: 0.000280583613917, consistent: 0.0101600838299, common_shift: 0.377447344495, partial_shift: 0.612111988061}
              2: {no_reference: 0.0003848003848, consistent: 0.0612088006803, common_shift: 0.384164230882, partial_shift: 0.554242168053}
              4: {no_reference: 0.000561167227834, consistent: 0.0407048687319, common_shift: 0.510257225043, partial_shift: 0.448476738998}
              8: {no_reference: 0.000434452047355, consistent: 0.0713975391395, common_shift: 0.392686465267, partial_shift: 0.535481543546}
              16: {no_reference: 0.000348310693138, consistent: 0.0714036920933, common_shift: 0.392720306513, partial_shift: 0.5355276907}
              32: {no_reference: 0.003108003108, consistent: 0.0712065712066, common_shift: 0.391636141636, partial_shift: 0.534049284049}
        detection:
          success: {effect: 0.00472999605834, pose: 0.00118249901458, held: 0.0508474576271, grip: 0.0177374852188, still: 0.256208119827, seen: 0.669294442255}
          failure: {effect: 0.00234375, pose: 0.9609375, held: 0.00234375, grip: 0.00234375, still: 0.0296875, seen: 0.00234375}
      observe:
        onset: 0.000946275946276
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.00741443788697, consistent: 0.908606121313, common_shift: 0.000834236699587, partial_shift: 0.0831452041003}
          failure: {no_reference: 0.00741443788697, consistent: 5.07159716951e-06, common_shift: 0.988708500823, partial_shift: 0.00387198969321}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.668168168168, consistent: 0.331444277634, common_shift: 0.000193777099151, partial_shift: 0.000193777099151}
              2: {no_reference: 0.834584584585, consistent: 0.165086101637, common_shift: 0.000164656889319, partial_shift: 0.000164656889319}
              4: {no_reference: 0.949149149149, consistent: 0.0504486691338, common_shift: 0.00020109085853, partial_shift: 0.00020109085853}
              8: {no_reference: 0.996996996997, consistent: 0.00264970853206, common_shift: 0.000176647235471, partial_shift: 0.000176647235471}
              16: {no_reference: 0.998837547225, consistent: 0.00102569362531, common_shift: 6.83795750209e-05, partial_shift: 6.83795750209e-05}
              32: {no_reference: 0.997416385766, consistent: 0.00227965961832, common_shift: 0.000151977307888, partial_shift: 0.000151977307888}
            consistent:
              1: {no_reference: 2.54736404583e-07, consistent: 0.94120693479, common_shift: 8.29887959688e-09, partial_shift: 0.0587928021748}
              2: {no_reference: 2.01500044769e-05, consistent: 0.979848054362, common_shift: 2.36518826711e-09, partial_shift: 0.020131793268}
              4: {no_reference: 2.07569686286e-08, consistent: 0.991487181929, common_shift: 6.61545758439e-10, partial_shift: 0.00851279665246}
              8: {no_reference: 0.0024612749026, consistent: 0.991360593105, common_shift: 0.00123397393755, partial_shift: 0.00494415805515}
              16: {no_reference: 7.14719550418e-06, consistent: 0.997846992418, common_shift: 1.02771189791e-10, partial_shift: 0.00214586028378}
              32: {no_reference: 9.34780744839e-07, consistent: 0.999998593776, common_shift: 1.07451468515e-10, partial_shift: 4.71335491723e-07}
            common_shift:
              1: {no_reference: 6.32258906466e-06, consistent: 0.213289184442, common_shift: 0.680059900749, partial_shift: 0.106644592221}
              2: {no_reference: 2.3572288197e-06, consistent: 0.425949245203, common_shift: 0.499998821386, partial_shift: 0.0740495761822}
              4: {no_reference: 9.67406707605e-07, consistent: 0.333333010864, common_shift: 0.499999516297, partial_shift: 0.166666505432}
              8: {no_reference: 2.83272986007e-07, consistent: 0.333333238909, common_shift: 0.499999858364, partial_shift: 0.166666619455}
              16: {no_reference: 1.4266818442e-07, consistent: 0.333333285777, common_shift: 0.499999928666, partial_shift: 0.166666642889}
              32: {no_reference: 2.70250701632e-07, consistent: 0.33333324325, common_shift: 0.499999864875, partial_shift: 0.166666621625}
            partial_shift:
              1: {no_reference: 9.9763062726e-05, consistent: 0.292507150121, common_shift: 2.21861173959e-05, partial_shift: 0.707370900698}
              2: {no_reference: 9.23520923521e-05, consistent: 0.148265999089, common_shift: 1.76476898163e-05, partial_shift: 0.851624001129}
              4: {no_reference: 7.3595702011e-05, consistent: 0.0748541193533, common_shift: 1.17362156237e-05, partial_shift: 0.925060548729}
              8: {no_reference: 4.51378750499e-05, consistent: 0.0288352178479, common_shift: 6.69310551689e-06, partial_shift: 0.971112951172}
              16: {no_reference: 2.81463186374e-05, consistent: 0.000126701335209, common_shift: 4.08713984546e-06, partial_shift: 0.999841065206}
              32: {no_reference: 0.00191261729723, consistent: 0.0166230054366, common_shift: 0.000536225981825, partial_shift: 0.980928151284}
          failure:
            no_reference:
              1: {no_reference: 0.668168168168, consistent: 0.000882922834142, common_shift: 0.326975756244, partial_shift: 0.00397315275364}
              2: {no_reference: 0.834584584585, consistent: 0.000440129708422, common_shift: 0.162994702019, partial_shift: 0.0019805836879}
              4: {no_reference: 0.949149149149, consistent: 0.000135301598716, common_shift: 0.0501066920579, partial_shift: 0.000608857194223}
              8: {no_reference: 0.996996996997, consistent: 7.99025189269e-06, common_shift: 0.00295905661759, partial_shift: 3.59561335171e-05}
              16: {no_reference: 0.998837547225, consistent: 3.09300073265e-06, common_shift: 0.00114544127133, partial_shift: 1.39185032969e-05}
              32: {no_reference: 0.997416385766, consistent: 6.87436159849e-06, common_shift: 0.00254580524531, partial_shift: 3.09346271932e-05}
            consistent:
              1: {no_reference: 2.54736404583e-07, consistent: 0.258687953502, common_shift: 0.704891187482, partial_shift: 0.0364206042792}
              2: {no_reference: 2.01500044769e-05, consistent: 0.0698852628531, common_shift: 0.860209324289, partial_shift: 0.0698852628531}
              4: {no_reference: 2.07569686286e-08, consistent: 0.0474216293401, common_shift: 0.833723483055, partial_shift: 0.118854866848}
              8: {no_reference: 0.0024612749026, consistent: 0.0181636396347, common_shift: 0.961211445828, partial_shift: 0.0181636396347}
              16: {no_reference: 7.14719550418e-06, consistent: 0.0819666272791, common_shift: 0.836059598246, partial_shift: 0.0819666272791}
              32: {no_reference: 9.34780744839e-07, consistent: 0.0819671364934, common_shift: 0.836064792232, partial_shift: 0.0819671364934}
            common_shift:
              1: {no_reference: 6.32258906466e-06, consistent: 8.84586190899e-07, common_shift: 0.983878474945, partial_shift: 0.0161143178798}
              2: {no_reference: 2.3572288197e-06, consistent: 3.19312955038e-07, common_shift: 0.984153557178, partial_shift: 0.0158437662806}
              4: {no_reference: 9.67406707605e-07, consistent: 1.25243742804e-07, common_shift: 0.999997780156, partial_shift: 1.12719368524e-06}
              8: {no_reference: 2.83272986007e-07, consistent: 3.61325305289e-08, common_shift: 0.993391931306, partial_shift: 0.00660774928894}
              16: {no_reference: 1.4266818442e-07, consistent: 1.81059709423e-08, common_shift: 0.999999676272, partial_shift: 1.6295373848e-07}
              32: {no_reference: 2.70250701632e-07, consistent: 3.44574974625e-08, common_shift: 0.999999385174, partial_shift: 3.10117477162e-07}
            partial_shift:
              1: {no_reference: 9.9763062726e-05, consistent: 0.0071126605901, common_shift: 0.564272921634, partial_shift: 0.428514654713}
              2: {no_reference: 9.23520923521e-05, consistent: 0.0612267079803, common_shift: 0.550992049115, partial_shift: 0.387688890812}
              4: {no_reference: 7.3595702011e-05, consistent: 0.0407247264103, common_shift: 0.510506151626, partial_shift: 0.448695526262}
              8: {no_reference: 4.51378750499e-05, consistent: 0.0714253472946, common_shift: 0.392839410121, partial_shift: 0.53569010471}
              16: {no_reference: 2.81463186374e-05, consistent: 0.0714265609772, common_shift: 0.392846085375, partial_shift: 0.535699207329}
              32: {no_reference: 0.00191261729723, consistent: 0.0712919559073, common_shift: 0.39210575749, partial_shift: 0.534689669305}
      pick-up:
        onset: 0.000528154016526
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.0237446674247, consistent: 0.973430644907, common_shift: 3.4443637505e-08, partial_shift: 0.00282465322438}
          failure: {no_reference: 0.0237446674247, consistent: 0.00259757516428, common_shift: 0.961968669172, partial_shift: 0.0116890882393}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.813626126126, consistent: 0.186046875763, common_shift: 0.000163499055455, partial_shift: 0.000163499055455}
              2: {no_reference: 0.955227955228, consistent: 0.0445019268549, common_shift: 0.000135058958588, partial_shift: 0.000135058958588}
              4: {no_reference: 0.983049716383, consistent: 0.0168162230446, common_shift: 6.70302861768e-05, partial_shift: 6.70302861768e-05}
              8: {no_reference: 0.999249249249, consistent: 0.000662427133015, common_shift: 4.41618088677e-05, partial_shift: 4.41618088677e-05}
              16: {no_reference: 0.999741677161, consistent: 0.000227931916736, common_shift: 1.51954611158e-05, partial_shift: 1.51954611158e-05}
              32: {no_reference: 0.999657275663, consistent: 0.000302403826921, common_shift: 2.0160255128e-05, partial_shift: 2.0160255128e-05}
            consistent:
              1: {no_reference: 1.61066515903e-07, consistent: 0.999750450685, common_shift: 5.19153678295e-09, partial_shift: 0.000249383057416}
              2: {no_reference: 1.16657920656e-05, consistent: 0.999958618891, common_shift: 1.36012543488e-09, partial_shift: 2.97139565844e-05}
              4: {no_reference: 1.15586871027e-08, consistent: 0.997633053736, common_shift: 3.6700595246e-10, partial_shift: 0.00236693433805}
              8: {no_reference: 0.000606718362859, consistent: 0.998177790825, common_shift: 4.50035000014e-07, partial_shift: 0.00121504077701}
              16: {no_reference: 0.00215391851282, consistent: 0.997845436714, common_shift: 2.95124706212e-11, partial_shift: 6.44743674552e-07}
              32: {no_reference: 9.34940837448e-08, consistent: 0.999828480047, common_shift: 1.06806988441e-11, partial_shift: 0.000171426448669}
            common_shift:
              1: {no_reference: 5.7693625215e-05, consistent: 0.266600860733, common_shift: 0.600041015275, partial_shift: 0.133300430367}
              2: {no_reference: 3.97782363324e-05, consistent: 0.388908430349, common_shift: 0.499980110882, partial_shift: 0.111071680533}
              4: {no_reference: 3.02314596127e-05, consistent: 0.33332325618, common_shift: 0.49998488427, partial_shift: 0.16666162809}
              8: {no_reference: 1.63590149419e-05, consistent: 0.333327880328, common_shift: 0.499991820493, partial_shift: 0.166663940164}
              16: {no_reference: 1.16096235072e-05, consistent: 0.333329463459, common_shift: 0.499994195188, partial_shift: 0.166664731729}
              32: {no_reference: 1.5978572734e-05, consistent: 0.333328007142, common_shift: 0.499992010714, partial_shift: 0.166664003571}
            partial_shift:
              1: {no_reference: 0.000320666987334, consistent: 0.323780348134, common_shift: 7.76467058388e-05, partial_shift: 0.675821338173}
              2: {no_reference: 0.0003552003552, consistent: 0.0582124926304, common_shift: 8.62725204112e-05, partial_shift: 0.941346034494}
              4: {no_reference: 0.000374111485223, consistent: 0.0333507297138, common_shift: 8.36155743382e-05, partial_shift: 0.966191543227}
              8: {no_reference: 0.000217226023678, consistent: 0.00875068363356, common_shift: 4.07143117973e-05, partial_shift: 0.990991376031}
              16: {no_reference: 0.000163910914418, consistent: 0.000925854314553, common_shift: 2.98662682114e-05, partial_shift: 0.998880368503}
              32: {no_reference: 0.003108003108, consistent: 0.0374216712154, common_shift: 0.00120715068437, partial_shift: 0.958263174992}
          failure:
            no_reference:
              1: {no_reference: 0.813626126126, consistent: 0.00049589500809, common_shift: 0.183646451329, partial_shift: 0.00223152753641}
              2: {no_reference: 0.955227955228, consistent: 0.000119127391855, common_shift: 0.0441168441168, partial_shift: 0.000536073263346}
              4: {no_reference: 0.983049716383, consistent: 4.51005329054e-05, common_shift: 0.016702230686, partial_shift: 0.000202952398074}
              8: {no_reference: 0.999249249249, consistent: 1.99756297317e-06, common_shift: 0.000739764154398, partial_shift: 8.98903337928e-06}
              16: {no_reference: 0.999741677161, consistent: 6.87333496145e-07, common_shift: 0.000254542504739, partial_shift: 3.09300073265e-06}
              32: {no_reference: 0.999657275663, consistent: 9.11905110004e-07, common_shift: 0.000337708859072, partial_shift: 4.10357299502e-06}
            consistent:
              1: {no_reference: 1.61066515903e-07, consistent: 0.258687977733, common_shift: 0.704891253509, partial_shift: 0.0364206076907}
              2: {no_reference: 1.16657920656e-05, consistent: 0.0698858557865, common_shift: 0.860216622635, partial_shift: 0.0698858557865}
              4: {no_reference: 1.15586871027e-08, consistent: 0.0474216297763, common_shift: 0.833723490724, partial_shift: 0.118854867941}
              8: {no_reference: 0.000606718362859, consistent: 0.0181974082452, common_shift: 0.962998465147, partial_shift: 0.0181974082452}
              16: {no_reference: 0.00215391851282, consistent: 0.081790662417, common_shift: 0.834264756653, partial_shift: 0.081790662417}
              32: {no_reference: 9.34940837448e-08, consistent: 0.0819672054513, common_shift: 0.836065495603, partial_shift: 0.0819672054513}
            common_shift:
              1: {no_reference: 5.7693625215e-05, consistent: 1.50380092894e-05, common_shift: 0.975983062066, partial_shift: 0.0239442062996}
              2: {no_reference: 3.97782363324e-05, consistent: 1.02978543727e-05, common_shift: 0.988987887143, partial_shift: 0.0109620367659}
              4: {no_reference: 3.02314596127e-05, consistent: 7.70249384759e-06, common_shift: 0.999892743602, partial_shift: 6.93224446283e-05}
              8: {no_reference: 1.63590149419e-05, consistent: 4.13717532641e-06, common_shift: 0.993392104001, partial_shift: 0.00658739980848}
              16: {no_reference: 1.16096235072e-05, consistent: 2.92864100753e-06, common_shift: 0.999959103966, partial_shift: 2.63577690678e-05}
              32: {no_reference: 1.5978572734e-05, consistent: 4.04014211875e-06, common_shift: 0.999943620006, partial_shift: 3.63612790687e-05}
            partial_shift:
              1: {no_reference: 0.000320666987334, consistent: 0.017783712173, common_shift: 0.410605151364, partial_shift: 0.571290469475}
              2: {no_reference: 0.0003552003552, consistent: 0.0918335953431, common_shift: 0.326318814913, partial_shift: 0.581492389389}
              4: {no_reference: 0.000374111485223, consistent: 0.0407124870865, common_shift: 0.510352725178, partial_shift: 0.44856067625}
              8: {no_reference: 0.000217226023678, consistent: 0.071413055284, common_shift: 0.392771804062, partial_shift: 0.53559791463}
              16: {no_reference: 0.000163910914418, consistent: 0.0714168635061, common_shift: 0.392792749284, partial_shift: 0.535626476296}
              32: {no_reference: 0.003108003108, consistent: 0.0712065712066, common_shift: 0.391636141636, partial_shift: 0.534049284049}
        detection:
          success: {effect: 0.0240677966102, pose: 0.00101694915254, held: 0.603728813559, grip: 0.135254237288, still: 0.140338983051, seen: 0.095593220339}
          failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
      stack:
        onset: 0.00136810980184
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.00301443578497, consistent: 0.991398457298, common_shift: 6.28931246076e-08, partial_shift: 0.00558704402369}
          failure: {no_reference: 0.00301443578497, consistent: 0.00265273320855, common_shift: 0.982395531568, partial_shift: 0.0119372994385}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.85842985843, consistent: 0.141071106041, common_shift: 0.000249517764389, partial_shift: 0.000249517764389}
              2: {no_reference: 0.778611945279, consistent: 0.221199705087, common_shift: 9.41748169731e-05, partial_shift: 9.41748169731e-05}
              4: {no_reference: 0.722291522292, consistent: 0.277505719971, common_shift: 0.000101378868921, partial_shift: 0.000101378868921}
              8: {no_reference: 0.993993993994, consistent: 0.00529941706412, common_shift: 0.000353294470942, partial_shift: 0.000353294470942}
              16: {no_reference: 0.996512641674, consistent: 0.00307708087594, common_shift: 0.000205138725063, partial_shift: 0.000205138725063}
              32: {no_reference: 0.99580162687, consistent: 0.00370444687978, common_shift: 0.000246963125318, partial_shift: 0.000246963125318}
            consistent:
              1: {no_reference: 3.78082453119e-07, consistent: 0.966432418854, common_shift: 1.24939169217e-08, partial_shift: 0.0335671905695}
              2: {no_reference: 2.91311493295e-05, consistent: 0.999895625439, common_shift: 3.44403122293e-09, partial_shift: 7.52399680271e-05}
              4: {no_reference: 2.97871906302e-08, consistent: 0.996912729964, common_shift: 9.52868657025e-10, partial_shift: 0.00308723929576}
              8: {no_reference: 9.4121166735e-06, consistent: 0.995189298591, common_shift: 1.18716850673e-06, partial_shift: 0.00480010212358}
              16: {no_reference: 5.8032254657e-06, consistent: 0.997383687049, common_shift: 8.33787687024e-11, partial_shift: 0.00261050964187}
              32: {no_reference: 1.21071624526e-07, consistent: 0.999999818232, common_shift: 1.38339349384e-11, partial_shift: 6.06825073378e-08}
            common_shift:
              1: {no_reference: 5.7693625215e-05, consistent: 0.266600860733, common_shift: 0.600041015275, partial_shift: 0.133300430367}
              2: {no_reference: 3.97782363324e-05, consistent: 0.388908430349, common_shift: 0.499980110882, partial_shift: 0.111071680533}
              4: {no_reference: 3.02314596127e-05, consistent: 0.33332325618, common_shift: 0.49998488427, partial_shift: 0.16666162809}
              8: {no_reference: 1.63590149419e-05, consistent: 0.333327880328, common_shift: 0.499991820493, partial_shift: 0.166663940164}
              16: {no_reference: 1.16096235072e-05, consistent: 0.333329463459, common_shift: 0.499994195188, partial_shift: 0.166664731729}
              32: {no_reference: 1.5978572734e-05, consistent: 0.333328007142, common_shift: 0.499992010714, partial_shift: 0.166664003571}
            partial_shift:
              1: {no_reference: 0.000249407656815, consistent: 0.516962158988, common_shift: 5.54623284038e-05, partial_shift: 0.482732971027}
              2: {no_reference: 0.0003552003552, consistent: 0.0582124926304, common_shift: 8.62725204112e-05, partial_shift: 0.941346034494}
              4: {no_reference: 0.000374111485223, consistent: 0.0333507297138, common_shift: 8.36155743382e-05, partial_shift: 0.966191543227}
              8: {no_reference: 0.000217226023678, consistent: 0.00875068363356, common_shift: 4.07143117973e-05, partial_shift: 0.990991376031}
              16: {no_reference: 0.000174155346569, consistent: 0.00100300752269, common_shift: 3.23550813771e-05, partial_shift: 0.998790482049}
              32: {no_reference: 0.003108003108, consistent: 0.0374216712154, common_shift: 0.00120715068437, partial_shift: 0.958263174992}
          failure:
            no_reference:
              1: {no_reference: 0.85842985843, consistent: 0.000376683303513, common_shift: 0.139498383401, partial_shift: 0.00169507486581}
              2: {no_reference: 0.778611945279, consistent: 0.000589059125644, common_shift: 0.21814822953, partial_shift: 0.0026507660654}
              4: {no_reference: 0.722291522292, consistent: 0.000738913909646, common_shift: 0.273644451205, partial_shift: 0.00332511259341}
              8: {no_reference: 0.993993993994, consistent: 1.59805037854e-05, common_shift: 0.00591811323519, partial_shift: 7.19122670342e-05}
              16: {no_reference: 0.996512641674, consistent: 9.27900219796e-06, common_shift: 0.00343632381398, partial_shift: 4.17555098908e-05}
              32: {no_reference: 0.99580162687, consistent: 1.11708375975e-05, common_shift: 0.00413693352363, partial_shift: 5.0268769189e-05}
            consistent:
              1: {no_reference: 3.78082453119e-07, consistent: 0.258687921594, common_shift: 0.704891100537, partial_shift: 0.0364205997869}
              2: {no_reference: 2.91311493295e-05, consistent: 0.0698846351908, common_shift: 0.860201598469, partial_shift: 0.0698846351908}
              4: {no_reference: 2.97871906302e-08, consistent: 0.0474216289118, common_shift: 0.833723475527, partial_shift: 0.118854865774}
              8: {no_reference: 9.4121166735e-06, consistent: 0.0182082842695, common_shift: 0.963574019344, partial_shift: 0.0182082842695}
              16: {no_reference: 5.8032254657e-06, consistent: 0.0819667374405, common_shift: 0.836060721893, partial_shift: 0.0819667374405}
              32: {no_reference: 1.21071624526e-07, consistent: 0.0819672031909, common_shift: 0.836065472547, partial_shift: 0.0819672031909}
            common_shift:
              1: {no_reference: 5.7693625215e-05, consistent: 1.50380092894e-05, common_shift: 0.975983062066, partial_shift: 0.0239442062996}
              2: {no_reference: 3.97782363324e-05, consistent: 1.02978543727e-05, common_shift: 0.988987887143, partial_shift: 0.0109620367659}
              4: {no_reference: 3.02314596127e-05, consistent: 7.70249384759e-06, common_shift: 0.999892743602, partial_shift: 6.93224446283e-05}
              8: {no_reference: 1.63590149419e-05, consistent: 4.13717532641e-06, common_shift: 0.993392104001, partial_shift: 0.00658739980848}
              16: {no_reference: 1.16096235072e-05, consistent: 2.92864100753e-06, common_shift: 0.999959103966, partial_shift: 2.63577690678e-05}
              32: {no_reference: 1.5978572734e-05, consistent: 4.04014211875e-06, common_shift: 0.999943620006, partial_shift: 3.63612790687e-05}
            partial_shift:
              1: {no_reference: 0.000249407656815, consistent: 0.0177849798349, common_shift: 0.410634420198, partial_shift: 0.57133119231}
              2: {no_reference: 0.0003552003552, consistent: 0.0918335953431, common_shift: 0.326318814913, partial_shift: 0.581492389389}
              4: {no_reference: 0.000374111485223, consistent: 0.0407124870865, common_shift: 0.510352725178, partial_shift: 0.44856067625}
              8: {no_reference: 0.000217226023678, consistent: 0.071413055284, common_shift: 0.392771804062, partial_shift: 0.53559791463}
              16: {no_reference: 0.000174155346569, consistent: 0.071416131761, common_shift: 0.392788724685, partial_shift: 0.535620988207}
              32: {no_reference: 0.003108003108, consistent: 0.0712065712066, common_shift: 0.391636141636, partial_shift: 0.534049284049}
        detection:
          success: {effect: 0.110169491525, pose: 0.00254237288136, held: 0.209322033898, grip: 0.18813559322, still: 0.200847457627, seen: 0.288983050847}
          failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        no_reference:
          1: {no_reference: 0.752252252252, consistent: 0.246874435572, common_shift: 0.000436656087681, partial_shift: 0.000436656087681}
          2: {no_reference: 0.876876876877, consistent: 0.122380298851, common_shift: 0.000371412136118, partial_shift: 0.000371412136118}
          4: {no_reference: 0.923723723724, consistent: 0.0756730037007, common_shift: 0.000301636287795, partial_shift: 0.000301636287795}
          8: {no_reference: 0.993993993994, consistent: 0.00529941706412, common_shift: 0.000353294470942, partial_shift: 0.000353294470942}
          16: {no_reference: 0.996512641674, consistent: 0.00307708087594, common_shift: 0.000205138725063, partial_shift: 0.000205138725063}
          32: {no_reference: 0.99580162687, consistent: 0.00370444687978, common_shift: 0.000246963125318, partial_shift: 0.000246963125318}
        consistent:
          1: {no_reference: 4.48972913078e-06, consistent: 0.986341502561, common_shift: 2.84236661339e-07, partial_shift: 0.013653723473}
          2: {no_reference: 0.000637243891582, consistent: 0.996146054485, common_shift: 1.472344292e-07, partial_shift: 0.00321655438887}
          4: {no_reference: 1.23244501232e-06, consistent: 0.997616873516, common_shift: 7.78970138578e-08, partial_shift: 0.00238181614163}
          8: {no_reference: 0.000742380702622, consistent: 0.996652003536, common_shift: 0.000186089533596, partial_shift: 0.0024195262277}
          16: {no_reference: 0.000837115273428, consistent: 0.998639168556, common_shift: 2.39714653161e-08, partial_shift: 0.000523692198822}
          32: {no_reference: 6.82389943732e-05, consistent: 0.999863401747, common_shift: 1.55804701667e-08, partial_shift: 6.83436780227e-05}
        common_shift:
          1: {no_reference: 5.7693625215e-05, consistent: 0.266600860733, common_shift: 0.600041015275, partial_shift: 0.133300430367}
          2: {no_reference: 3.97782363324e-05, consistent: 0.388908430349, common_shift: 0.499980110882, partial_shift: 0.111071680533}
          4: {no_reference: 3.02314596127e-05, consistent: 0.33332325618, common_shift: 0.49998488427, partial_shift: 0.16666162809}
          8: {no_reference: 1.63590149419e-05, consistent: 0.333327880328, common_shift: 0.499991820493, partial_shift: 0.166663940164}
          16: {no_reference: 1.16096235072e-05, consistent: 0.333329463459, common_shift: 0.499994195188, partial_shift: 0.166664731729}
          32: {no_reference: 1.5978572734e-05, consistent: 0.333328007142, common_shift: 0.499992010714, partial_shift: 0.166664003571}
        partial_shift:
          1: {no_reference: 0.000561167227834, consistent: 0.309528764564, common_shift: 0.000194135444638, partial_shift: 0.689715932763}
          2: {no_reference: 0.000577200577201, consistent: 0.130991036197, common_shift: 0.000194132330249, partial_shift: 0.868237630896}
          4: {no_reference: 0.000561167227834, consistent: 0.0667077002079, common_shift: 0.000167246795303, partial_shift: 0.932563885769}
          8: {no_reference: 0.000434452047355, consistent: 0.0262539521899, common_shift: 0.000122151781522, partial_shift: 0.973189443981}
          16: {no_reference: 0.000348310693138, consistent: 0.00300919727762, common_shift: 9.70708799231e-05, partial_shift: 0.996545421149}
          32: {no_reference: 0.003108003108, consistent: 0.0374216712154, common_shift: 0.00120715068437, partial_shift: 0.958263174992}
      failure:
        no_reference:
          1: {no_reference: 0.752252252252, consistent: 0.000659195781147, common_shift: 0.244122170951, partial_shift: 0.00296638101516}
          2: {no_reference: 0.876876876877, consistent: 0.0003276003276, common_shift: 0.121321321321, partial_shift: 0.0014742014742}
          4: {no_reference: 0.923723723724, consistent: 0.000202952398074, common_shift: 0.0751600380869, partial_shift: 0.000913285791335}
          8: {no_reference: 0.993993993994, consistent: 1.59805037854e-05, common_shift: 0.00591811323519, partial_shift: 7.19122670342e-05}
          16: {no_reference: 0.996512641674, consistent: 9.27900219796e-06, common_shift: 0.00343632381398, partial_shift: 4.17555098908e-05}
          32: {no_reference: 0.99580162687, consistent: 1.11708375975e-05, common_shift: 0.00413693352363, partial_shift: 5.0268769189e-05}
        consistent:
          1: {no_reference: 4.48972913078e-06, consistent: 0.25868685796, common_shift: 0.704888202272, partial_shift: 0.0364204500382}
          2: {no_reference: 0.000637243891582, consistent: 0.0698421362156, common_shift: 0.859678483677, partial_shift: 0.0698421362156}
          4: {no_reference: 1.23244501232e-06, consistent: 0.0474215718798, common_shift: 0.833722472843, partial_shift: 0.118854722833}
          8: {no_reference: 0.000742380702622, consistent: 0.0181949380435, common_shift: 0.96286774321, partial_shift: 0.0181949380435}
          16: {no_reference: 0.000837115273428, consistent: 0.0818985971087, common_shift: 0.835365690509, partial_shift: 0.0818985971087}
          32: {no_reference: 6.82389943732e-05, consistent: 0.0819616197546, common_shift: 0.836008521497, partial_shift: 0.0819616197546}
        common_shift:
          1: {no_reference: 5.7693625215e-05, consistent: 1.50380092894e-05, common_shift: 0.975983062066, partial_shift: 0.0239442062996}
          2: {no_reference: 3.97782363324e-05, consistent: 1.02978543727e-05, common_shift: 0.988987887143, partial_shift: 0.0109620367659}
          4: {no_reference: 3.02314596127e-05, consistent: 7.70249384759e-06, common_shift: 0.999892743602, partial_shift: 6.93224446283e-05}
          8: {no_reference: 1.63590149419e-05, consistent: 4.13717532641e-06, common_shift: 0.993392104001, partial_shift: 0.00658739980848}
          16: {no_reference: 1.16096235072e-05, consistent: 2.92864100753e-06, common_shift: 0.999959103966, partial_shift: 2.63577690678e-05}
          32: {no_reference: 1.5978572734e-05, consistent: 4.04014211875e-06, common_shift: 0.999943620006, partial_shift: 3.63612790687e-05}
        partial_shift:
          1: {no_reference: 0.000561167227834, consistent: 0.017779433814, common_shift: 0.41050636905, partial_shift: 0.571153029908}
          2: {no_reference: 0.000577200577201, consistent: 0.0918132010205, common_shift: 0.326246346323, partial_shift: 0.58136325208}
          4: {no_reference: 0.000561167227834, consistent: 0.0407048687319, common_shift: 0.510257225043, partial_shift: 0.448476738998}
          8: {no_reference: 0.000434452047355, consistent: 0.0713975391395, common_shift: 0.392686465267, partial_shift: 0.535481543546}
          16: {no_reference: 0.000348310693138, consistent: 0.0714036920933, common_shift: 0.392720306513, partial_shift: 0.5355276907}
          32: {no_reference: 0.003108003108, consistent: 0.0712065712066, common_shift: 0.391636141636, partial_shift: 0.534049284049}
  external:
    prior: 0.0619834710744
    onset: 0.0524109014675
    recovery: 0.0243902439024
    tick_onset: 0.11963190184
    evidence_weight: 1
    cpt:
      success: {no_reference: 0.278502088272, as_expected: 0.658826179491, displaced: 0.0049649806848, gone: 0.0374603333104, all_shifted: 0.0202464182416}
      failure: {no_reference: 0.278502088272, as_expected: 0.208840042194, displaced: 0.199953231888, gone: 0.312149212002, all_shifted: 0.000555425644133}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0408163265306, pose: 0.34693877551, held: 0.183673469388, grip: 0.102040816327, still: 0.0408163265306, seen: 0.285714285714}
      failure: {effect: 0.0232558139535, pose: 0.0232558139535, held: 0.325581395349, grip: 0.0232558139535, still: 0.418604651163, seen: 0.186046511628}
    by_action:  # the emissions within these actions
      move-to-obj:
        onset: 0.045756995716
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.000277696767646, as_expected: 0.974454687899, displaced: 0.000409553992547, gone: 0.0199634256428, all_shifted: 0.00489463569773}
          failure: {no_reference: 0.000277696767646, as_expected: 0.406837151642, displaced: 0.476039394889, gone: 0.1168319856, all_shifted: 1.37711006035e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.996523813084, as_expected: 0.0024974546773, displaced: 6.74987750621e-05, gone: 0.000877484075807, all_shifted: 3.37493875311e-05}
              2: {no_reference: 0.998220978125, as_expected: 0.00127813222103, displaced: 3.4544114082e-05, gone: 0.000449073483066, all_shifted: 1.7272057041e-05}
              4: {no_reference: 0.975381342374, as_expected: 0.02460220521, displaced: 1.13464939248e-06, gone: 1.47504421022e-05, all_shifted: 5.6732469624e-07}
              8: {no_reference: 0.971447657704, as_expected: 0.0237884237823, displaced: 8.779939962e-07, gone: 0.00476260152284, all_shifted: 4.389969981e-07}
              16: {no_reference: 0.99037850994, as_expected: 0.00370878189134, displaced: 4.77468854365e-07, gone: 0.00591199196507, all_shifted: 2.38734427183e-07}
              32: {no_reference: 0.998422428651, as_expected: 2.46217203835e-05, displaced: 0.000515098977264, gone: 0.00103751792545, all_shifted: 3.32725951128e-07}
            as_expected:
              1: {no_reference: 4.44076644676e-05, as_expected: 0.864808422727, displaced: 0.000110774571886, gone: 0.129805977692, all_shifted: 0.00523041734489}
              2: {no_reference: 0.000206750231315, as_expected: 0.958117026604, displaced: 8.96080144836e-06, gone: 0.0400767066879, all_shifted: 0.00159055567524}
              4: {no_reference: 2.81411021263e-05, as_expected: 0.969003678741, displaced: 0.000912381220542, gone: 0.0246062594113, all_shifted: 0.00544953952494}
              8: {no_reference: 0.000149264588489, as_expected: 0.99646153881, displaced: 1.37894017213e-06, gone: 0.00226017425346, all_shifted: 0.00112764340762}
              16: {no_reference: 1.55590114587e-05, as_expected: 0.999982967887, displaced: 7.2259310419e-07, gone: 7.49345493967e-07, all_shifted: 1.16314738161e-09}
              32: {no_reference: 6.99197138843e-08, as_expected: 0.999980130577, displaced: 2.12907113498e-09, gone: 1.97953418488e-05, all_shifted: 2.03229517429e-09}
            displaced:
              1: {no_reference: 0.0178176053662, as_expected: 0.249134605534, displaced: 0.504452113753, gone: 0.000598633922174, all_shifted: 0.227997041424}
              2: {no_reference: 0.00562786051851, as_expected: 0.104926968608, displaced: 0.823064534565, gone: 0.000892669024299, all_shifted: 0.065487967284}
              4: {no_reference: 0.00300536387791, as_expected: 0.0876728916668, displaced: 0.901007772549, gone: 0.0010392464883, all_shifted: 0.0072747254181}
              8: {no_reference: 0.00338010454742, as_expected: 0.0135457892544, displaced: 0.977053755418, gone: 0.000752543847467, all_shifted: 0.00526780693227}
              16: {no_reference: 0.000711777545791, as_expected: 0.011082927799, displaced: 0.983279548967, gone: 0.000615718211056, all_shifted: 0.00431002747739}
              32: {no_reference: 0.011673151751, as_expected: 0.0677598918316, displaced: 0.890451448937, gone: 0.00376443843509, all_shifted: 0.0263510690456}
            gone:
              1: {no_reference: 0.00134468360462, as_expected: 0.769338706263, displaced: 2.27754512712e-07, gone: 0.209266514497, all_shifted: 0.0200498678807}
              2: {no_reference: 0.000416608213984, as_expected: 0.541918418552, displaced: 1.14071717433e-06, gone: 0.435404152124, all_shifted: 0.0222596803926}
              4: {no_reference: 0.00607128963632, as_expected: 0.586567034423, displaced: 1.50290628604e-05, gone: 0.399641252357, all_shifted: 0.00770539452035}
              8: {no_reference: 0.000492406572332, as_expected: 0.0860735670371, displaced: 4.88153216076e-05, gone: 0.876307562814, all_shifted: 0.0370776482546}
              16: {no_reference: 0.000468753854884, as_expected: 0.0389834791037, displaced: 7.36927771336e-05, gone: 0.959073911499, all_shifted: 0.00140016276554}
              32: {no_reference: 0.0034627300893, as_expected: 0.431751200477, displaced: 0.000816164840222, gone: 0.548462772629, all_shifted: 0.0155071319642}
            all_shifted:
              1: {no_reference: 0.00016339989428, as_expected: 0.0144997856984, displaced: 0.000163105189145, gone: 0.0529054498762, all_shifted: 0.932268259342}
              2: {no_reference: 0.000128174317071, as_expected: 0.0585631887969, displaced: 0.00568204082306, gone: 0.00583089940469, all_shifted: 0.929795696658}
              4: {no_reference: 0.000251581820698, as_expected: 0.000726017947143, displaced: 0.00039600978935, gone: 0.0439562804911, all_shifted: 0.954670109952}
              8: {no_reference: 0.000174950576462, as_expected: 0.0182483218129, displaced: 0.0180217992978, gone: 0.018338930819, all_shifted: 0.945215997494}
              16: {no_reference: 0.000168184532069, as_expected: 0.000478530337154, displaced: 0.000261016547539, gone: 0.000565535853, all_shifted: 0.99852673273}
              32: {no_reference: 0.000454349258275, as_expected: 0.00135823590206, displaced: 0.000740855946579, gone: 0.00160518788425, all_shifted: 0.995841371009}
          failure:
            no_reference:
              1: {no_reference: 0.996523813084, as_expected: 3.34022176464e-05, displaced: 5.84538808813e-05, gone: 0.00337598026276, all_shifted: 8.35055441161e-06}
              2: {no_reference: 0.998220978125, as_expected: 1.70943845412e-05, displaced: 0.00169782354865, gone: 5.98303458942e-05, all_shifted: 4.2735961353e-06}
              4: {no_reference: 0.975381342374, as_expected: 0.0120346229932, displaced: 0.00021366008216, gone: 0.012339851682, all_shifted: 3.052286888e-05}
              8: {no_reference: 0.971447657704, as_expected: 0.00380956865201, displaced: 0.00761428165553, gone: 0.0171236363401, all_shifted: 4.85564848223e-06}
              16: {no_reference: 0.99037850994, as_expected: 4.77159208241e-05, displaced: 0.00473917114861, gone: 0.00482267401005, all_shifted: 1.1928980206e-05}
              32: {no_reference: 0.998422428651, as_expected: 1.51586732336e-05, displaced: 2.65276781587e-05, gone: 0.00153209532935, all_shifted: 3.78966830839e-06}
            as_expected:
              1: {no_reference: 4.44076644676e-05, as_expected: 0.959519716684, displaced: 0.00683700616272, gone: 0.0332190358128, all_shifted: 0.000379833675707}
              2: {no_reference: 0.000206750231315, as_expected: 0.973833793861, displaced: 0.013541275777, gone: 0.0122777931751, all_shifted: 0.000140386955767}
              4: {no_reference: 2.81411021263e-05, as_expected: 0.81120917946, displaced: 0.152302806541, gone: 0.0364377251483, all_shifted: 2.21477484617e-05}
              8: {no_reference: 0.000149264588489, as_expected: 0.85242740628, displaced: 0.120537936471, gone: 0.0268752232528, all_shifted: 1.01694080907e-05}
              16: {no_reference: 1.55590114587e-05, as_expected: 0.999196469118, displaced: 0.000506553345648, gone: 0.000253276672824, all_shifted: 2.8141852536e-05}
              32: {no_reference: 6.99197138843e-08, as_expected: 0.982971498757, displaced: 0.0109468487076, gone: 0.0054734243538, all_shifted: 0.000608158261534}
            displaced:
              1: {no_reference: 0.0178176053662, as_expected: 0.000213370946465, displaced: 0.95001928068, gone: 0.0318430575337, all_shifted: 0.000106685473233}
              2: {no_reference: 0.00562786051851, as_expected: 0.00485849245672, displaced: 0.918469655801, gone: 0.0709761531948, all_shifted: 6.7838028806e-05}
              4: {no_reference: 0.00300536387791, as_expected: 5.7663480128e-05, displaced: 0.992317031707, gone: 0.00459110919523, all_shifted: 2.8831740064e-05}
              8: {no_reference: 0.00338010454742, as_expected: 3.49918495945e-05, displaced: 0.938983276049, gone: 0.0575841316289, all_shifted: 1.74959247972e-05}
              16: {no_reference: 0.000711777545791, as_expected: 0.00012934257656, displaced: 0.713188011073, gone: 0.285906197517, all_shifted: 6.46712882798e-05}
              32: {no_reference: 0.011673151751, as_expected: 0.0041074346065, displaced: 0.941091350274, gone: 0.041074346065, all_shifted: 0.00205371730325}
            gone:
              1: {no_reference: 0.00134468360462, as_expected: 0.00779599599833, displaced: 0.0935722939584, gone: 0.897216250389, all_shifted: 7.07760494889e-05}
              2: {no_reference: 0.000416608213984, as_expected: 0.0892463362428, displaced: 0.0348991954931, gone: 0.875384652043, all_shifted: 5.32080068302e-05}
              4: {no_reference: 0.00607128963632, as_expected: 0.000284115774687, displaced: 0.0316742304054, gone: 0.961875658925, all_shifted: 9.47052582291e-05}
              8: {no_reference: 0.000492406572332, as_expected: 0.000207373518562, displaced: 0.00830532323542, gone: 0.990925772167, all_shifted: 6.91245061874e-05}
              16: {no_reference: 0.000468753854884, as_expected: 0.000160882712456, displaced: 0.000697158420643, gone: 0.998619577441, all_shifted: 5.36275708187e-05}
              32: {no_reference: 0.0034627300893, as_expected: 0.00107534028591, displaced: 0.00465980790562, gone: 0.990443674957, all_shifted: 0.000358446761971}
            all_shifted:
              1: {no_reference: 0.00016339989428, as_expected: 0.289406129053, displaced: 0.277090974625, gone: 0.432569799276, all_shifted: 0.000769697151737}
              2: {no_reference: 0.000128174317071, as_expected: 0.289416325217, displaced: 0.27710073691, gone: 0.432585039287, all_shifted: 0.000769724269194}
              4: {no_reference: 0.000251581820698, as_expected: 0.289380604492, displaced: 0.277066536216, gone: 0.432531648204, all_shifted: 0.000769629267267}
              8: {no_reference: 0.000174950576462, as_expected: 0.289402785668, displaced: 0.277087773512, gone: 0.432564801983, all_shifted: 0.000769688259756}
              16: {no_reference: 0.000168184532069, as_expected: 0.289404744123, displaced: 0.277089648629, gone: 0.432567729248, all_shifted: 0.000769693468413}
              32: {no_reference: 0.000454349258275, as_expected: 0.289321912763, displaced: 0.277010342007, gone: 0.4324439228, all_shifted: 0.000769473172242}
        detection:
          success: {effect: 0.00394996708361, pose: 0.565832784727, held: 0.0177748518762, grip: 0.00987491770902, still: 0.0362080315997, seen: 0.366359447005}
          failure: {effect: 0.00664451827243, pose: 0.00664451827243, held: 0.093023255814, grip: 0.00664451827243, still: 0.548172757475, seen: 0.338870431894}
      observe:
        onset: 0.000743417042092
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.316150259095, as_expected: 0.456491974521, displaced: 0.0241012227437, gone: 0.0568067648937, all_shifted: 0.146449778746}
          failure: {no_reference: 0.316150259095, as_expected: 0.15802357304, displaced: 0.152847024973, gone: 0.372977102141, all_shifted: 2.04075126782e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.999626216461, as_expected: 0.000268543513688, displaced: 7.25793280237e-06, gone: 9.43531264308e-05, all_shifted: 3.62896640119e-06}
              2: {no_reference: 0.99421710103, as_expected: 0.0041547041145, displaced: 0.000112289300392, gone: 0.0014597609051, all_shifted: 5.6144650196e-05}
              4: {no_reference: 0.993294965444, as_expected: 0.00670454343911, displaced: 3.38701311188e-08, gone: 4.40311704544e-07, all_shifted: 1.69350655594e-08}
              8: {no_reference: 0.944430232251, as_expected: 0.0360430274629, displaced: 1.42304732676e-08, gone: 0.0195267189399, all_shifted: 7.11523663378e-09}
              16: {no_reference: 0.992020064689, as_expected: 0.00775484851899, displaced: 1.81764310982e-08, gone: 0.000225059527179, all_shifted: 9.08821554909e-09}
              32: {no_reference: 0.999941135397, as_expected: 9.18720909834e-07, displaced: 1.9220111092e-05, gone: 3.87133554275e-05, all_shifted: 1.24151474302e-08}
            as_expected:
              1: {no_reference: 0.00862210003789, as_expected: 0.874585074483, displaced: 0.0691328575825, gone: 0.0475762930113, all_shifted: 8.36748849513e-05}
              2: {no_reference: 0.00590288489166, as_expected: 0.95560284808, displaced: 0.0120159253146, gone: 0.0144454438767, all_shifted: 0.0120328978366}
              4: {no_reference: 9.51757274897e-05, as_expected: 0.971666858522, displaced: 0.00692138608309, gone: 0.0109157079734, all_shifted: 0.0104008716936}
              8: {no_reference: 0.000467798297946, as_expected: 0.987864938535, displaced: 0.00387242765605, gone: 4.52577559293e-05, all_shifted: 0.00774957775473}
              16: {no_reference: 7.7410045365e-05, as_expected: 0.999914603419, displaced: 3.91759466801e-06, gone: 4.06263482815e-06, all_shifted: 6.30609391908e-09}
              32: {no_reference: 5.657140487e-07, as_expected: 0.999825164559, displaced: 1.87394926328e-08, gone: 0.000174233099423, all_shifted: 1.78876975131e-08}
            displaced:
              1: {no_reference: 0.0498330691262, as_expected: 0.308387612281, displaced: 0.498736121438, gone: 0.000165532678113, all_shifted: 0.142877664477}
              2: {no_reference: 0.0024557936808, as_expected: 0.164919622897, displaced: 0.723647073689, gone: 0.000242226382666, all_shifted: 0.108735283351}
              4: {no_reference: 0.0015251100276, as_expected: 0.116067101349, displaced: 0.880440804186, gone: 0.000245873054675, all_shifted: 0.00172111138272}
              8: {no_reference: 0.00190130880792, as_expected: 0.00279208625935, displaced: 0.994065677706, gone: 0.000155115903297, all_shifted: 0.00108581132308}
              16: {no_reference: 0.000148286988706, as_expected: 0.00173060233208, displaced: 0.997351954087, gone: 9.61445740045e-05, all_shifted: 0.000673012018032}
              32: {no_reference: 0.00778210116732, as_expected: 0.0423291827954, displaced: 0.931075745906, gone: 0.00235162126641, all_shifted: 0.0164613488649}
            gone:
              1: {no_reference: 0.00328260997598, as_expected: 0.165165480199, displaced: 9.96132190618e-07, gone: 0.686721125337, all_shifted: 0.144829788356}
              2: {no_reference: 0.00024996492839, as_expected: 0.133695927565, displaced: 1.216988967e-06, gone: 0.775636341947, all_shifted: 0.0904165485708}
              4: {no_reference: 0.000533288954542, as_expected: 0.0490619657808, displaced: 2.18895270901e-06, gone: 0.912909940792, all_shifted: 0.0374926155197}
              8: {no_reference: 2.37877571175e-05, as_expected: 0.0198664266908, displaced: 3.38998817035e-06, gone: 0.935864431769, all_shifted: 0.0442419637944}
              16: {no_reference: 2.04696006499e-05, as_expected: 0.00354403112779, displaced: 6.69949173495e-06, gone: 0.996301509437, all_shifted: 0.000127290342964}
              32: {no_reference: 0.00111700970623, as_expected: 0.432767487195, displaced: 0.000818085987137, gone: 0.549753783356, all_shifted: 0.0155436337556}
            all_shifted:
              1: {no_reference: 8.48422527994e-05, as_expected: 0.0918904615624, displaced: 7.63490360256e-05, gone: 0.0247648779277, all_shifted: 0.883183469221}
              2: {no_reference: 4.00544740848e-05, as_expected: 0.0289503932401, displaced: 0.0281814236006, gone: 0.0282211203885, all_shifted: 0.914607008297}
              4: {no_reference: 2.07918860081e-05, as_expected: 3.12935657221e-05, displaced: 1.70692176666e-05, gone: 0.0449976678994, all_shifted: 0.954933177431}
              8: {no_reference: 1.00546308312e-05, as_expected: 0.0182912812315, displaced: 0.0182845794146, gone: 0.0182939619582, all_shifted: 0.945120122765}
              16: {no_reference: 9.29196309771e-06, as_expected: 1.35945504847e-05, displaced: 7.41520935529e-06, gone: 1.60662869365e-05, all_shifted: 0.99995363199}
              32: {no_reference: 6.78133221306e-05, as_expected: 0.000109531738809, displaced: 5.97445848051e-05, gone: 0.000129446600411, all_shifted: 0.999633463754}
          failure:
            no_reference:
              1: {no_reference: 0.999626216461, as_expected: 3.59163630607e-06, displaced: 6.28536353562e-06, gone: 0.000363008630404, all_shifted: 8.97909076517e-07}
              2: {no_reference: 0.99421710103, as_expected: 4.89917622954e-07, displaced: 0.00578057186147, gone: 1.71471168034e-06, all_shifted: 1.22479405739e-07}
              4: {no_reference: 0.993294965444, as_expected: 0.00632939173114, displaced: 6.3779129003e-06, gone: 0.000368353781552, all_shifted: 9.11130414329e-07}
              8: {no_reference: 0.944430232251, as_expected: 0.00430870263174, displaced: 0.0170736330184, gone: 0.034187329446, all_shifted: 1.02652419769e-07}
              16: {no_reference: 0.992020064689, as_expected: 9.29565393204e-07, displaced: 0.00398857330732, gone: 0.00399020004676, all_shifted: 2.32391348301e-07}
              32: {no_reference: 0.999941135397, as_expected: 5.65622135581e-07, displaced: 9.89838737267e-07, gone: 5.71677361699e-05, all_shifted: 1.41405533895e-07}
            as_expected:
              1: {no_reference: 0.00862210003789, as_expected: 0.90934945955, displaced: 0.00338733421521, gone: 0.0784529209629, all_shifted: 0.000188185234178}
              2: {no_reference: 0.00590288489166, as_expected: 0.982778684426, displaced: 0.00590405252639, gone: 0.00535316885999, all_shifted: 6.1209296267e-05}
              4: {no_reference: 9.51757274897e-05, as_expected: 0.989429611579, displaced: 0.00921300092135, gone: 0.00124794252626, all_shifted: 1.42692460881e-05}
              8: {no_reference: 0.000467798297946, as_expected: 0.992327813387, displaced: 0.00443875805636, gone: 0.00275875543826, all_shifted: 6.8748208724e-06}
              16: {no_reference: 7.7410045365e-05, as_expected: 0.99961279583, displaced: 0.000199153365629, gone: 9.95766828145e-05, all_shifted: 1.10640758683e-05}
              32: {no_reference: 5.657140487e-07, as_expected: 0.995945092098, displaced: 0.00260636283489, gone: 0.00130318141745, all_shifted: 0.000144797935272}
            displaced:
              1: {no_reference: 0.0498330691262, as_expected: 0.000140147712177, displaced: 0.84188608134, gone: 0.108070627965, all_shifted: 7.00738560887e-05}
              2: {no_reference: 0.0024557936808, as_expected: 0.0329445992884, displaced: 0.895500553571, gone: 0.0690619962959, all_shifted: 3.70571643225e-05}
              4: {no_reference: 0.0015251100276, as_expected: 3.63833070241e-05, displaced: 0.952063290081, gone: 0.0463570249307, all_shifted: 1.8191653512e-05}
              8: {no_reference: 0.00190130880792, as_expected: 2.50176486697e-05, displaced: 0.939043589111, gone: 0.0590175756079, all_shifted: 1.25088243348e-05}
              16: {no_reference: 0.000148286988706, as_expected: 3.03207397277e-05, displaced: 0.995281224746, gone: 0.00452500715589, all_shifted: 1.51603698638e-05}
              32: {no_reference: 0.00778210116732, as_expected: 0.0029355264144, displaced: 0.958459345067, gone: 0.029355264144, all_shifted: 0.0014677632072}
            gone:
              1: {no_reference: 0.00328260997598, as_expected: 0.0333552421936, displaced: 0.0365982041239, gone: 0.92673626162, all_shifted: 2.76820861892e-05}
              2: {no_reference: 0.00024996492839, as_expected: 0.00127790735999, displaced: 0.0621536514365, gone: 0.936306874777, all_shifted: 1.16014983297e-05}
              4: {no_reference: 0.000533288954542, as_expected: 1.52453880492e-05, displaced: 0.0232026420313, gone: 0.97624374183, all_shifted: 5.0817960164e-06}
              8: {no_reference: 2.37877571175e-05, as_expected: 7.68045805627e-06, displaced: 0.00771496914891, gone: 0.992251002483, all_shifted: 2.56015268542e-06}
              16: {no_reference: 2.04696006499e-05, as_expected: 4.62303408955e-06, displaced: 2.00331477214e-05, gone: 0.999953333206, all_shifted: 1.54101136318e-06}
              32: {no_reference: 0.00111700970623, as_expected: 0.000206702860883, displaced: 0.00089571239716, gone: 0.997711674082, all_shifted: 6.89009536277e-05}
            all_shifted:
              1: {no_reference: 8.48422527994e-05, as_expected: 0.289428867831, displaced: 0.277112745796, gone: 0.432603786493, all_shifted: 0.000769757627211}
              2: {no_reference: 4.00544740848e-05, as_expected: 0.289441831807, displaced: 0.277125158113, gone: 0.432623163499, all_shifted: 0.000769792105871}
              4: {no_reference: 2.07918860081e-05, as_expected: 0.289447407429, displaced: 0.277130496475, gone: 0.432631497275, all_shifted: 0.000769806934653}
              8: {no_reference: 1.00546308312e-05, as_expected: 0.289450515365, displaced: 0.277133472158, gone: 0.432636142646, all_shifted: 0.000769815200438}
              16: {no_reference: 9.29196309771e-06, as_expected: 0.289450736122, displaced: 0.277133683521, gone: 0.432636472607, all_shifted: 0.000769815787557}
              32: {no_reference: 6.78133221306e-05, as_expected: 0.289433796914, displaced: 0.27711746513, gone: 0.432611153898, all_shifted: 0.000769770736473}
      pick-up:
        onset: 0.089274868238
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.546356338781, as_expected: 0.450891828485, displaced: 0.00224751040225, gone: 0.000496203808778, all_shifted: 8.11852273172e-06}
          failure: {no_reference: 0.546356338781, as_expected: 0.256278231704, displaced: 0.12132360374, gone: 0.0760324665146, all_shifted: 9.35926089868e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.993612581055, as_expected: 0.00458901943651, displaced: 0.000124027552338, gone: 0.0016123581804, all_shifted: 6.20137761691e-05}
              2: {no_reference: 0.999942796724, as_expected: 4.10974990687e-05, displaced: 1.11074321807e-06, gone: 1.44396618349e-05, all_shifted: 5.55371609036e-07}
              4: {no_reference: 0.999595752748, as_expected: 0.000403977097045, displaced: 1.86313529143e-08, gone: 2.42207587886e-07, all_shifted: 9.31567645714e-09}
              8: {no_reference: 0.999762459715, as_expected: 0.000197907019819, displaced: 7.30444256406e-09, gone: 3.96223088422e-05, all_shifted: 3.65222128203e-09}
              16: {no_reference: 0.999957027735, as_expected: 1.65644568617e-05, displaced: 2.13250939868e-09, gone: 2.64046090445e-05, all_shifted: 1.06625469934e-09}
              32: {no_reference: 0.998299840934, as_expected: 6.95851094189e-08, displaced: 0.000566689284305, gone: 0.00113339925608, all_shifted: 9.40339316472e-10}
            as_expected:
              1: {no_reference: 7.70256835012e-05, as_expected: 0.995842938654, displaced: 0.000193348940028, gone: 0.00384794304135, all_shifted: 3.87436814206e-05}
              2: {no_reference: 0.000303077043632, as_expected: 0.99869845407, displaced: 1.33354284097e-05, gone: 0.000965148698636, all_shifted: 1.9984758823e-05}
              4: {no_reference: 3.75104337754e-05, as_expected: 0.999730175545, displaced: 8.93562905067e-06, gone: 0.00020328787352, all_shifted: 2.00905187909e-05}
              8: {no_reference: 0.0838064520386, as_expected: 0.916166784874, displaced: 1.97822554261e-06, gone: 1.88604115641e-05, all_shifted: 5.92444993555e-06}
              16: {no_reference: 0.024268120926, as_expected: 0.97572815502, displaced: 1.82674118218e-06, gone: 1.89437217928e-06, all_shifted: 2.9404781344e-09}
              32: {no_reference: 9.32414686131e-08, as_expected: 0.997359102576, displaced: 2.84154457988e-09, gone: 0.00264079862857, all_shifted: 2.71238346261e-09}
            displaced:
              1: {no_reference: 0.0695993659029, as_expected: 0.235999948921, displaced: 0.614599888999, gone: 0.000567073268495, all_shifted: 0.0792337229088}
              2: {no_reference: 0.0515940296566, as_expected: 0.0748444308575, displaced: 0.826212216329, gone: 0.000636741020483, all_shifted: 0.0467125821359}
              4: {no_reference: 0.0423916296865, as_expected: 0.0465693109016, displaced: 0.906622917373, gone: 0.000552017754827, all_shifted: 0.00386412428379}
              8: {no_reference: 0.0978229411197, as_expected: 0.00467180576141, displaced: 0.895428895003, gone: 0.000259544764523, all_shifted: 0.00181681335166}
              16: {no_reference: 0.000749239521885, as_expected: 0.00395441609901, displaced: 0.993538826113, gone: 0.000219689783278, all_shifted: 0.00153782848295}
              32: {no_reference: 0.011673151751, as_expected: 0.0677598918316, displaced: 0.890451448937, gone: 0.00376443843509, all_shifted: 0.0263510690456}
            gone:
              1: {no_reference: 0.191964430835, as_expected: 0.616485069674, displaced: 3.16980975948e-06, gone: 0.185227368052, all_shifted: 0.00631996162966}
              2: {no_reference: 0.0602939113435, as_expected: 0.379867146, displaced: 1.03180129584e-05, gone: 0.546897585216, all_shifted: 0.012931039428}
              4: {no_reference: 0.122289809722, as_expected: 0.300425874723, displaced: 2.12981308239e-05, gone: 0.566343474265, all_shifted: 0.010919543159}
              8: {no_reference: 0.000492406572332, as_expected: 0.0860735670371, displaced: 4.88153216076e-05, gone: 0.876307562814, all_shifted: 0.0370776482546}
              16: {no_reference: 0.000468753854884, as_expected: 0.0389834791037, displaced: 7.36927771336e-05, gone: 0.959073911499, all_shifted: 0.00140016276554}
              32: {no_reference: 0.0034627300893, as_expected: 0.431751200477, displaced: 0.000816164840222, gone: 0.548462772629, all_shifted: 0.0155071319642}
            all_shifted:
              1: {no_reference: 0.000441179714557, as_expected: 0.0638030854789, displaced: 0.000717708146971, gone: 0.0327986779232, all_shifted: 0.902239348736}
              2: {no_reference: 0.000320435792678, as_expected: 0.0342640160762, displaced: 0.0227292558698, gone: 0.0233247188198, all_shifted: 0.919361573442}
              4: {no_reference: 0.000251581820698, as_expected: 0.000726017947143, displaced: 0.00039600978935, gone: 0.0439562804911, all_shifted: 0.954670109952}
              8: {no_reference: 0.000174950576462, as_expected: 0.0182483218129, displaced: 0.0180217992978, gone: 0.018338930819, all_shifted: 0.945215997494}
              16: {no_reference: 0.000168184532069, as_expected: 0.000478530337154, displaced: 0.000261016547539, gone: 0.000565535853, all_shifted: 0.99852673273}
              32: {no_reference: 0.000454349258275, as_expected: 0.00135823590206, displaced: 0.000740855946579, gone: 0.00160518788425, all_shifted: 0.995841371009}
          failure:
            no_reference:
              1: {no_reference: 0.993612581055, as_expected: 1.04854509536e-06, displaced: 1.83495391689e-06, gone: 0.00638427331013, all_shifted: 2.62136273841e-07}
              2: {no_reference: 0.999942796724, as_expected: 5.49658666919e-07, displaced: 5.45923970628e-05, gone: 1.92380533422e-06, all_shifted: 1.3741466673e-07}
              4: {no_reference: 0.999595752748, as_expected: 0.000197612857031, displaced: 3.50837573334e-06, gone: 0.000202624822365, all_shifted: 5.01196533334e-07}
              8: {no_reference: 0.999762459715, as_expected: 3.16935827954e-05, displaced: 6.33467691808e-05, gone: 0.000142459536939, all_shifted: 4.03964100019e-08}
              16: {no_reference: 0.999957027735, as_expected: 2.13112643252e-07, displaced: 2.11664633703e-05, gone: 2.1539410496e-05, all_shifted: 5.32781608129e-08}
              32: {no_reference: 0.998299840934, as_expected: 1.27852298009e-07, displaced: 2.23741521515e-07, gone: 0.00169977550894, all_shifted: 3.19630745022e-08}
            as_expected:
              1: {no_reference: 7.70256835012e-05, as_expected: 0.945990651571, displaced: 0.00911902158768, gone: 0.0443066888473, all_shifted: 0.000506612310426}
              2: {no_reference: 0.000303077043632, as_expected: 0.907580154362, displaced: 0.0823733001198, gone: 0.00963331901082, all_shifted: 0.000110149463391}
              4: {no_reference: 3.75104337754e-05, as_expected: 0.872158713874, displaced: 0.126180674048, gone: 0.00160475255482, all_shifted: 1.83490895079e-05}
              8: {no_reference: 0.0838064520386, as_expected: 0.750971475458, displaced: 0.0584514834345, gone: 0.106759191886, all_shifted: 1.13971831376e-05}
              16: {no_reference: 0.024268120926, as_expected: 0.974760402374, displaced: 0.000624520735919, gone: 0.000312260367959, all_shifted: 3.46955964399e-05}
              32: {no_reference: 9.32414686131e-08, as_expected: 0.982971475833, displaced: 0.0109468484523, gone: 0.00547342422616, all_shifted: 0.000608158247351}
            displaced:
              1: {no_reference: 0.0695993659029, as_expected: 0.000253491245013, displaced: 0.813369115677, gone: 0.116651281553, all_shifted: 0.000126745622506}
              2: {no_reference: 0.0515940296566, as_expected: 0.006425479439, displaced: 0.921358289895, gone: 0.0205324834965, all_shifted: 8.97175128208e-05}
              4: {no_reference: 0.0423916296865, as_expected: 0.000100530347677, displaced: 0.949453448045, gone: 0.00800412674705, all_shifted: 5.02651738386e-05}
              8: {no_reference: 0.0978229411197, as_expected: 0.000182645437338, displaced: 0.86192985282, gone: 0.0399732379046, all_shifted: 9.1322718669e-05}
              16: {no_reference: 0.000749239521885, as_expected: 0.000388381946756, displaced: 0.940706834897, gone: 0.0579613526608, all_shifted: 0.000194190973378}
              32: {no_reference: 0.011673151751, as_expected: 0.0041074346065, displaced: 0.941091350274, gone: 0.041074346065, all_shifted: 0.00205371730325}
            gone:
              1: {no_reference: 0.191964430835, as_expected: 0.00914664904849, displaced: 0.0188745638905, gone: 0.779931318256, all_shifted: 8.30379704982e-05}
              2: {no_reference: 0.0602939113435, as_expected: 0.0060112531218, displaced: 0.0357946525386, gone: 0.897845609758, all_shifted: 5.45732384329e-05}
              4: {no_reference: 0.122289809722, as_expected: 0.000124950263301, displaced: 0.102048662313, gone: 0.775494927614, all_shifted: 4.1650087767e-05}
              8: {no_reference: 0.000492406572332, as_expected: 0.000207373518562, displaced: 0.00830532323542, gone: 0.990925772167, all_shifted: 6.91245061874e-05}
              16: {no_reference: 0.000468753854884, as_expected: 0.000160882712456, displaced: 0.000697158420643, gone: 0.998619577441, all_shifted: 5.36275708187e-05}
              32: {no_reference: 0.0034627300893, as_expected: 0.00107534028591, displaced: 0.00465980790562, gone: 0.990443674957, all_shifted: 0.000358446761971}
            all_shifted:
              1: {no_reference: 0.000441179714557, as_expected: 0.289325724732, displaced: 0.277013991765, gone: 0.432449620478, all_shifted: 0.000769483310458}
              2: {no_reference: 0.000320435792678, as_expected: 0.289360674474, displaced: 0.277047454284, gone: 0.432501859187, all_shifted: 0.000769576261899}
              4: {no_reference: 0.000251581820698, as_expected: 0.289380604492, displaced: 0.277066536216, gone: 0.432531648204, all_shifted: 0.000769629267267}
              8: {no_reference: 0.000174950576462, as_expected: 0.289402785668, displaced: 0.277087773512, gone: 0.432564801983, all_shifted: 0.000769688259756}
              16: {no_reference: 0.000168184532069, as_expected: 0.289404744123, displaced: 0.277089648629, gone: 0.432567729248, all_shifted: 0.000769693468413}
              32: {no_reference: 0.000454349258275, as_expected: 0.289321912763, displaced: 0.277010342007, gone: 0.4324439228, all_shifted: 0.000769473172242}
        detection:
          success: {effect: 0.0389030612245, pose: 0.0650510204082, held: 0.50318877551, grip: 0.206632653061, still: 0.0389030612245, seen: 0.147321428571}
          failure: {effect: 0.00581395348837, pose: 0.00581395348837, held: 0.623062015504, grip: 0.00581395348837, still: 0.312984496124, seen: 0.046511627907}
      stack:
        onset: 0.0378636805236
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.158104807104, as_expected: 0.720583666449, displaced: 0.00432423076625, gone: 0.116972716048, all_shifted: 1.45796328452e-05}
          failure: {no_reference: 0.158104807104, as_expected: 0.119429310556, displaced: 0.454459832484, gone: 0.26795117568, all_shifted: 5.48741764242e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.999618001438, as_expected: 0.000274445568934, displaced: 7.41744780902e-06, gone: 9.64268215172e-05, all_shifted: 3.70872390451e-06}
              2: {no_reference: 0.999895351654, as_expected: 7.51842482961e-05, displaced: 2.03200671071e-06, gone: 2.64160872392e-05, all_shifted: 1.01600335535e-06}
              4: {no_reference: 0.905846044746, as_expected: 0.0941536696931, displaced: 1.96938687991e-08, gone: 2.56020294389e-07, all_shifted: 9.84693439957e-09}
              8: {no_reference: 0.900417797726, as_expected: 0.0955271899035, displaced: 1.73872259396e-08, gone: 0.00405498628927, all_shifted: 8.6936129698e-09}
              16: {no_reference: 0.920832129651, as_expected: 0.0285043058194, displaced: 7.54551864508e-09, gone: 0.0506635532112, all_shifted: 3.77275932254e-09}
              32: {no_reference: 0.998422428651, as_expected: 2.46217203835e-05, displaced: 0.000515098977264, gone: 0.00103751792545, all_shifted: 3.32725951128e-07}
            as_expected:
              1: {no_reference: 0.00207211365473, as_expected: 0.68885820321, displaced: 0.00627332330077, gone: 0.302778784588, all_shifted: 1.75752472641e-05}
              2: {no_reference: 0.0413834595692, as_expected: 0.744392312601, displaced: 1.02778890281e-05, gone: 0.214198547276, all_shifted: 1.54026647757e-05}
              4: {no_reference: 0.0160996147392, as_expected: 0.872035854623, displaced: 0.00181187329117, gone: 0.110023204111, all_shifted: 2.94532360268e-05}
              8: {no_reference: 0.014487318055, as_expected: 0.958763476901, displaced: 4.36773440613e-06, gone: 0.026731756686, all_shifted: 1.30806236516e-05}
              16: {no_reference: 6.78325269971e-05, as_expected: 0.992223826807, displaced: 0.00385410952262, gone: 0.00385422607622, all_shifted: 5.06754771456e-09}
              32: {no_reference: 7.00223357736e-08, as_expected: 0.978891333075, displaced: 2.13220365738e-09, gone: 0.0211085927348, all_shifted: 2.03528530932e-09}
            displaced:
              1: {no_reference: 0.0186660627646, as_expected: 0.642294871586, displaced: 0.290522581595, gone: 0.000344763492429, all_shifted: 0.0481717205621}
              2: {no_reference: 0.00844179077776, as_expected: 0.0895372804026, displaced: 0.845376371893, gone: 0.000761740835512, all_shifted: 0.0558828160909}
              4: {no_reference: 0.00567679843606, as_expected: 0.0483547844253, displaced: 0.941382959632, gone: 0.000573182188372, all_shifted: 0.0040122753186}
              8: {no_reference: 0.00585018094746, as_expected: 0.00514807465634, displaced: 0.986713711216, gone: 0.000286004147575, all_shifted: 0.00200202903302}
              16: {no_reference: 0.000790863939768, as_expected: 0.00425859119054, displaced: 0.993057837674, gone: 0.000236588399475, all_shifted: 0.00165611879632}
              32: {no_reference: 0.011673151751, as_expected: 0.0677598918316, displaced: 0.890451448937, gone: 0.00376443843509, all_shifted: 0.0263510690456}
            gone:
              1: {no_reference: 0.0251803386167, as_expected: 0.509733948623, displaced: 8.80822600784e-08, gone: 0.464910006408, all_shifted: 0.000175618269293}
              2: {no_reference: 8.44476109426e-05, as_expected: 0.423116147858, displaced: 1.91471155813e-07, gone: 0.576559252025, all_shifted: 0.000239961034661}
              4: {no_reference: 0.000663250128338, as_expected: 0.46211574989, displaced: 1.05554410004e-06, gone: 0.5366787674, all_shifted: 0.000541177038113}
              8: {no_reference: 0.000234479320158, as_expected: 0.276875667659, displaced: 1.52535582427e-05, gone: 0.711288768447, all_shifted: 0.0115858310163}
              16: {no_reference: 0.000468753854884, as_expected: 0.0389834791037, displaced: 7.36927771336e-05, gone: 0.959073911499, all_shifted: 0.00140016276554}
              32: {no_reference: 0.0034627300893, as_expected: 0.431751200477, displaced: 0.000816164840222, gone: 0.548462772629, all_shifted: 0.0155071319642}
            all_shifted:
              1: {no_reference: 0.000441179714557, as_expected: 0.0638030854789, displaced: 0.000717708146971, gone: 0.0327986779232, all_shifted: 0.902239348736}
              2: {no_reference: 0.000320435792678, as_expected: 0.0342640160762, displaced: 0.0227292558698, gone: 0.0233247188198, all_shifted: 0.919361573442}
              4: {no_reference: 0.000251581820698, as_expected: 0.000726017947143, displaced: 0.00039600978935, gone: 0.0439562804911, all_shifted: 0.954670109952}
              8: {no_reference: 0.000174950576462, as_expected: 0.0182483218129, displaced: 0.0180217992978, gone: 0.018338930819, all_shifted: 0.945215997494}
              16: {no_reference: 0.000168184532069, as_expected: 0.000478530337154, displaced: 0.000261016547539, gone: 0.000565535853, all_shifted: 0.99852673273}
              32: {no_reference: 0.000454349258275, as_expected: 0.00135823590206, displaced: 0.000740855946579, gone: 0.00160518788425, all_shifted: 0.995841371009}
          failure:
            no_reference:
              1: {no_reference: 0.999618001438, as_expected: 3.67057336774e-06, displaced: 6.42350339354e-06, gone: 0.000370986842061, all_shifted: 9.17643341935e-07}
              2: {no_reference: 0.999895351654, as_expected: 1.00555203183e-06, displaced: 9.98719734501e-05, gone: 3.51943211142e-06, all_shifted: 2.51388007958e-07}
              4: {no_reference: 0.905846044746, as_expected: 0.0050445825239, displaced: 8.95604222192e-05, gone: 0.0890070179621, all_shifted: 1.27943460313e-05}
              8: {no_reference: 0.900417797726, as_expected: 0.0473589890608, displaced: 0.00176932164675, gone: 0.0504527632647, all_shifted: 1.12830131026e-06}
              16: {no_reference: 0.920832129651, as_expected: 0.000392617755664, displaced: 0.0389950085409, gone: 0.0396820896134, all_shifted: 9.8154438916e-05}
              32: {no_reference: 0.998422428651, as_expected: 1.51586732336e-05, displaced: 2.65276781587e-05, gone: 0.00153209532935, all_shifted: 3.78966830839e-06}
            as_expected:
              1: {no_reference: 0.00207211365473, as_expected: 0.944103171617, displaced: 0.00910082693594, gone: 0.0442182862961, all_shifted: 0.000505601496441}
              2: {no_reference: 0.0413834595692, as_expected: 0.751186348472, displaced: 0.0239248093943, gone: 0.183257346026, all_shifted: 0.000248036537581}
              4: {no_reference: 0.0160996147392, as_expected: 0.890868707227, displaced: 0.0818218169405, gone: 0.0110831341284, all_shifted: 0.000126726964565}
              8: {no_reference: 0.014487318055, as_expected: 0.822348891227, displaced: 0.143209375976, gone: 0.0199048119334, all_shifted: 4.96028080791e-05}
              16: {no_reference: 6.78325269971e-05, as_expected: 0.996134092047, displaced: 0.0024416199169, gone: 0.00122080995845, all_shifted: 0.000135645550939}
              32: {no_reference: 7.00223357736e-08, as_expected: 0.982971498656, displaced: 0.0109468487065, gone: 0.00547342435324, all_shifted: 0.000608158261471}
            displaced:
              1: {no_reference: 0.0186660627646, as_expected: 0.000358474999138, displaced: 0.815833651564, gone: 0.164962573173, all_shifted: 0.000179237499569}
              2: {no_reference: 0.00844179077776, as_expected: 0.00972611615418, displaced: 0.95061669128, gone: 0.0310795982333, all_shifted: 0.000135803555056}
              4: {no_reference: 0.00567679843606, as_expected: 0.000186036309931, displaced: 0.979232120297, gone: 0.0148120268023, all_shifted: 9.30181549655e-05}
              8: {no_reference: 0.00585018094746, as_expected: 0.00010782698736, displaced: 0.893466307473, gone: 0.100521771099, all_shifted: 5.391349368e-05}
              16: {no_reference: 0.000790863939768, as_expected: 0.000388365768463, displaced: 0.940667649163, gone: 0.0579589382442, all_shifted: 0.000194182884231}
              32: {no_reference: 0.011673151751, as_expected: 0.0041074346065, displaced: 0.941091350274, gone: 0.041074346065, all_shifted: 0.00205371730325}
            gone:
              1: {no_reference: 0.0251803386167, as_expected: 0.00991866766026, displaced: 0.02046766258, gone: 0.944343284392, all_shifted: 9.00467513499e-05}
              2: {no_reference: 8.44476109426e-05, as_expected: 0.00703685151359, displaced: 0.34225173896, gone: 0.650563077769, all_shifted: 6.38841465643e-05}
              4: {no_reference: 0.000663250128338, as_expected: 0.000285661669598, displaced: 0.031846572232, gone: 0.967109295414, all_shifted: 9.52205565325e-05}
              8: {no_reference: 0.000234479320158, as_expected: 0.000207427032195, displaced: 0.00830746645996, gone: 0.991181484844, all_shifted: 6.91423440648e-05}
              16: {no_reference: 0.000468753854884, as_expected: 0.000160882712456, displaced: 0.000697158420643, gone: 0.998619577441, all_shifted: 5.36275708187e-05}
              32: {no_reference: 0.0034627300893, as_expected: 0.00107534028591, displaced: 0.00465980790562, gone: 0.990443674957, all_shifted: 0.000358446761971}
            all_shifted:
              1: {no_reference: 0.000441179714557, as_expected: 0.289325724732, displaced: 0.277013991765, gone: 0.432449620478, all_shifted: 0.000769483310458}
              2: {no_reference: 0.000320435792678, as_expected: 0.289360674474, displaced: 0.277047454284, gone: 0.432501859187, all_shifted: 0.000769576261899}
              4: {no_reference: 0.000251581820698, as_expected: 0.289380604492, displaced: 0.277066536216, gone: 0.432531648204, all_shifted: 0.000769629267267}
              8: {no_reference: 0.000174950576462, as_expected: 0.289402785668, displaced: 0.277087773512, gone: 0.432564801983, all_shifted: 0.000769688259756}
              16: {no_reference: 0.000168184532069, as_expected: 0.289404744123, displaced: 0.277089648629, gone: 0.432567729248, all_shifted: 0.000769693468413}
              32: {no_reference: 0.000454349258275, as_expected: 0.289321912763, displaced: 0.277010342007, gone: 0.4324439228, all_shifted: 0.000769473172242}
        detection:
          success: {effect: 0.140306122449, pose: 0.130102040816, held: 0.19387755102, grip: 0.225765306122, still: 0.015306122449, seen: 0.294642857143}
          failure: {effect: 0.0139534883721, pose: 0.0139534883721, held: 0.195348837209, grip: 0.0139534883721, still: 0.551162790698, seen: 0.211627906977}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        no_reference:
          1: {no_reference: 0.996523813084, as_expected: 0.0024974546773, displaced: 6.74987750621e-05, gone: 0.000877484075807, all_shifted: 3.37493875311e-05}
          2: {no_reference: 0.998220978125, as_expected: 0.00127813222103, displaced: 3.4544114082e-05, gone: 0.000449073483066, all_shifted: 1.7272057041e-05}
          4: {no_reference: 0.975381342374, as_expected: 0.02460220521, displaced: 1.13464939248e-06, gone: 1.47504421022e-05, all_shifted: 5.6732469624e-07}
          8: {no_reference: 0.971447657704, as_expected: 0.0237884237823, displaced: 8.779939962e-07, gone: 0.00476260152284, all_shifted: 4.389969981e-07}
          16: {no_reference: 0.99037850994, as_expected: 0.00370878189134, displaced: 4.77468854365e-07, gone: 0.00591199196507, all_shifted: 2.38734427183e-07}
          32: {no_reference: 0.998422428651, as_expected: 2.46217203835e-05, displaced: 0.000515098977264, gone: 0.00103751792545, all_shifted: 3.32725951128e-07}
        as_expected:
          1: {no_reference: 0.00174078044713, as_expected: 0.818730924546, displaced: 0.00850767209245, gone: 0.169315837063, all_shifted: 0.00170478585056}
          2: {no_reference: 0.0133353899198, as_expected: 0.901582589569, displaced: 0.00113634506748, gone: 0.0822427243713, all_shifted: 0.00170295107255}
          4: {no_reference: 0.00318838687091, as_expected: 0.958943747914, displaced: 0.00145653368023, gone: 0.0331365181885, all_shifted: 0.00327481334623}
          8: {no_reference: 0.0272258609404, as_expected: 0.966132313914, displaced: 0.000490938438169, gone: 0.00468060936281, all_shifted: 0.00147027734488}
          16: {no_reference: 0.00531807011657, as_expected: 0.993681980694, displaced: 0.000490499988018, gone: 0.000508659650474, all_shifted: 7.89550541563e-07}
          32: {no_reference: 1.43125654321e-05, as_expected: 0.99189957004, displaced: 8.69512681848e-07, gone: 0.00808441789299, all_shifted: 8.29989378127e-07}
        displaced:
          1: {no_reference: 0.0391987318057, as_expected: 0.34517284062, displaced: 0.4989120146, gone: 0.000829399717333, all_shifted: 0.115887013257}
          2: {no_reference: 0.0135068652444, as_expected: 0.125199734547, displaced: 0.782087471026, gone: 0.00106514012902, all_shifted: 0.0781407890532}
          4: {no_reference: 0.0102182371849, as_expected: 0.0870386119655, displaced: 0.894489327337, gone: 0.00103172793907, all_shifted: 0.00722209557348}
          8: {no_reference: 0.0152104704634, as_expected: 0.0133849941065, displaced: 0.965455649161, gone: 0.000743610783694, all_shifted: 0.00520527548586}
          16: {no_reference: 0.00142355509158, as_expected: 0.0110750336009, displaced: 0.982579174152, gone: 0.000615279644497, all_shifted: 0.00430695751148}
          32: {no_reference: 0.011673151751, as_expected: 0.0677598918316, displaced: 0.890451448937, gone: 0.00376443843509, all_shifted: 0.0263510690456}
        gone:
          1: {no_reference: 0.0223217478367, as_expected: 0.556267153282, displaced: 6.97358147086e-06, gone: 0.407500209714, all_shifted: 0.0139039155852}
          2: {no_reference: 0.0024996492839, as_expected: 0.403229920434, displaced: 1.09525964224e-05, gone: 0.580533147166, all_shifted: 0.01372633052}
          4: {no_reference: 0.00789267652722, as_expected: 0.339582146562, displaced: 2.40740415238e-05, gone: 0.640158351405, all_shifted: 0.0123427514652}
          8: {no_reference: 0.000492406572332, as_expected: 0.0860735670371, displaced: 4.88153216076e-05, gone: 0.876307562814, all_shifted: 0.0370776482546}
          16: {no_reference: 0.000468753854884, as_expected: 0.0389834791037, displaced: 7.36927771336e-05, gone: 0.959073911499, all_shifted: 0.00140016276554}
          32: {no_reference: 0.0034627300893, as_expected: 0.431751200477, displaced: 0.000816164840222, gone: 0.548462772629, all_shifted: 0.0155071319642}
        all_shifted:
          1: {no_reference: 0.000441179714557, as_expected: 0.0638030854789, displaced: 0.000717708146971, gone: 0.0327986779232, all_shifted: 0.902239348736}
          2: {no_reference: 0.000320435792678, as_expected: 0.0342640160762, displaced: 0.0227292558698, gone: 0.0233247188198, all_shifted: 0.919361573442}
          4: {no_reference: 0.000251581820698, as_expected: 0.000726017947143, displaced: 0.00039600978935, gone: 0.0439562804911, all_shifted: 0.954670109952}
          8: {no_reference: 0.000174950576462, as_expected: 0.0182483218129, displaced: 0.0180217992978, gone: 0.018338930819, all_shifted: 0.945215997494}
          16: {no_reference: 0.000168184532069, as_expected: 0.000478530337154, displaced: 0.000261016547539, gone: 0.000565535853, all_shifted: 0.99852673273}
          32: {no_reference: 0.000454349258275, as_expected: 0.00135823590206, displaced: 0.000740855946579, gone: 0.00160518788425, all_shifted: 0.995841371009}
      failure:
        no_reference:
          1: {no_reference: 0.996523813084, as_expected: 3.34022176464e-05, displaced: 5.84538808813e-05, gone: 0.00337598026276, all_shifted: 8.35055441161e-06}
          2: {no_reference: 0.998220978125, as_expected: 1.70943845412e-05, displaced: 0.00169782354865, gone: 5.98303458942e-05, all_shifted: 4.2735961353e-06}
          4: {no_reference: 0.975381342374, as_expected: 0.0120346229932, displaced: 0.00021366008216, gone: 0.012339851682, all_shifted: 3.052286888e-05}
          8: {no_reference: 0.971447657704, as_expected: 0.00380956865201, displaced: 0.00761428165553, gone: 0.0171236363401, all_shifted: 4.85564848223e-06}
          16: {no_reference: 0.99037850994, as_expected: 4.77159208241e-05, displaced: 0.00473917114861, gone: 0.00482267401005, all_shifted: 1.1928980206e-05}
          32: {no_reference: 0.998422428651, as_expected: 1.51586732336e-05, displaced: 2.65276781587e-05, gone: 0.00153209532935, all_shifted: 3.78966830839e-06}
        as_expected:
          1: {no_reference: 0.00174078044713, as_expected: 0.933629338431, displaced: 0.0109277934115, gone: 0.0530949880769, all_shifted: 0.000607099633972}
          2: {no_reference: 0.0133353899198, as_expected: 0.929888248024, displaced: 0.0296163517044, gone: 0.0268529676831, all_shifted: 0.000307042669035}
          4: {no_reference: 0.00318838687091, as_expected: 0.902559127368, displaced: 0.0828955233227, gone: 0.0112285725004, all_shifted: 0.000128389938522}
          8: {no_reference: 0.0272258609404, as_expected: 0.879269495319, displaced: 0.0576099555622, gone: 0.0358054609391, all_shifted: 8.92272387746e-05}
          16: {no_reference: 0.00531807011657, as_expected: 0.990903796608, displaced: 0.00242879996263, gone: 0.00121439998131, all_shifted: 0.000134933331257}
          32: {no_reference: 1.43125654321e-05, as_expected: 0.982957498642, displaced: 0.0109466927955, gone: 0.00547334639776, all_shifted: 0.000608149599751}
        displaced:
          1: {no_reference: 0.0391987318057, as_expected: 0.000643209420513, displaced: 0.863845153828, gone: 0.0959913002353, all_shifted: 0.000321604710256}
          2: {no_reference: 0.0135068652444, as_expected: 0.0175235700493, displaced: 0.912728690015, gone: 0.0559961970547, all_shifted: 0.000244677636196}
          4: {no_reference: 0.0102182371849, as_expected: 0.000334865357876, displaced: 0.962617816534, gone: 0.0266616482442, all_shifted: 0.000167432678938}
          8: {no_reference: 0.0152104704634, as_expected: 0.000280350167136, displaced: 0.92301239943, gone: 0.0613566048561, all_shifted: 0.000140175083568}
          16: {no_reference: 0.00142355509158, as_expected: 0.000388119858396, displaced: 0.940072026008, gone: 0.0579222391128, all_shifted: 0.000194059929198}
          32: {no_reference: 0.011673151751, as_expected: 0.0041074346065, displaced: 0.941091350274, gone: 0.041074346065, all_shifted: 0.00205371730325}
        gone:
          1: {no_reference: 0.0223217478367, as_expected: 0.0201226279067, displaced: 0.041524040559, gone: 0.915848900163, all_shifted: 0.000182683535096}
          2: {no_reference: 0.0024996492839, as_expected: 0.0140573004718, displaced: 0.083705705919, gone: 0.899609724943, all_shifted: 0.000127619382319}
          4: {no_reference: 0.00789267652722, as_expected: 0.000283595128949, displaced: 0.0316161869789, gone: 0.960113009655, all_shifted: 9.45317096496e-05}
          8: {no_reference: 0.000492406572332, as_expected: 0.000207373518562, displaced: 0.00830532323542, gone: 0.990925772167, all_shifted: 6.91245061874e-05}
          16: {no_reference: 0.000468753854884, as_expected: 0.000160882712456, displaced: 0.000697158420643, gone: 0.998619577441, all_shifted: 5.36275708187e-05}
          32: {no_reference: 0.0034627300893, as_expected: 0.00107534028591, displaced: 0.00465980790562, gone: 0.990443674957, all_shifted: 0.000358446761971}
        all_shifted:
          1: {no_reference: 0.000441179714557, as_expected: 0.289325724732, displaced: 0.277013991765, gone: 0.432449620478, all_shifted: 0.000769483310458}
          2: {no_reference: 0.000320435792678, as_expected: 0.289360674474, displaced: 0.277047454284, gone: 0.432501859187, all_shifted: 0.000769576261899}
          4: {no_reference: 0.000251581820698, as_expected: 0.289380604492, displaced: 0.277066536216, gone: 0.432531648204, all_shifted: 0.000769629267267}
          8: {no_reference: 0.000174950576462, as_expected: 0.289402785668, displaced: 0.277087773512, gone: 0.432564801983, all_shifted: 0.000769688259756}
          16: {no_reference: 0.000168184532069, as_expected: 0.289404744123, displaced: 0.277089648629, gone: 0.432567729248, all_shifted: 0.000769693468413}
          32: {no_reference: 0.000454349258275, as_expected: 0.289321912763, displaced: 0.277010342007, gone: 0.4324439228, all_shifted: 0.000769473172242}
