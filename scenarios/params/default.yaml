# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1;
# autoregressive emissions, run-length classes from 1, 2, 4, 8, 16, 32 ticks; the no-evidence symbols
# unobserved, idle and no_reference tied across latents;
# per-action tables (emissions, detection, onset) smoothed towards each type's). Samples per estimate:
#   models.vision.cpt.success: 43979
#   models.vision.cpt.failure: 2113
#   models.vision.next.success: 43144
#   models.vision.next.failure: 2066
#   models.vision.prior: 340
#   models.vision.onset: 503
#   models.vision.recovery: 46
#   models.vision.detection.success: 119
#   models.vision.detection.failure: 37
#   models.vision.by_action.move-to-obj.cpt.success: 9931
#   models.vision.by_action.move-to-obj.cpt.failure: 88
#   models.vision.by_action.move-to-obj.next.success: 9649
#   models.vision.by_action.move-to-obj.next.failure: 86
#   models.vision.by_action.move-to-obj.onset: 2
#   models.vision.by_action.move-to-obj.detection.success: 52
#   models.vision.by_action.move-to-obj.detection.failure: 22
#   models.vision.by_action.observe.cpt.success: 5427
#   models.vision.by_action.observe.cpt.failure: 802
#   models.vision.by_action.observe.next.success: 5286
#   models.vision.by_action.observe.next.failure: 767
#   models.vision.by_action.observe.onset: 141
#   models.vision.by_action.pick-up.cpt.success: 12231
#   models.vision.by_action.pick-up.cpt.failure: 525
#   models.vision.by_action.pick-up.next.success: 12020
#   models.vision.by_action.pick-up.next.failure: 523
#   models.vision.by_action.pick-up.onset: 213
#   models.vision.by_action.pick-up.detection.success: 42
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
#   models.vision.by_action.stack.detection.success: 25
#   models.vision.by_action.stack.detection.failure: 5
#   models.vision.tick_onset: 251
#   models.gripper.cpt.success: 29927
#   models.gripper.cpt.failure: 2410
#   models.gripper.next.success: 29369
#   models.gripper.next.failure: 2363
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
#   models.gripper.by_action.observe.cpt.success: 4595
#   models.gripper.by_action.observe.cpt.failure: 1634
#   models.gripper.by_action.observe.next.success: 4463
#   models.gripper.by_action.observe.next.failure: 1590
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
#   models.localization.cpt.success: 36628
#   models.localization.cpt.failure: 2608
#   models.localization.next.success: 35849
#   models.localization.next.failure: 2545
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
#   models.localization.by_action.observe.cpt.success: 3814
#   models.localization.by_action.observe.cpt.failure: 2415
#   models.localization.by_action.observe.next.success: 3696
#   models.localization.by_action.observe.next.failure: 2357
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
#   models.external.cpt.success: 33805
#   models.external.cpt.failure: 2183
#   models.external.next.success: 33090
#   models.external.next.failure: 2144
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
#   models.external.by_action.observe.cpt.success: 5019
#   models.external.by_action.observe.cpt.failure: 1210
#   models.external.by_action.observe.next.success: 4880
#   models.external.by_action.observe.next.failure: 1173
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
  min_grip_fraction: 0.5
  min_grip_force_N: 2
  closed_gap_m: 0.01
  finger_hold_tolerance_m: 0.025
  markers_frame: true

baselines:
  flat_ticks_per_action: 20

probability_maps:  # calibrated probability = sigmoid(slope * logit(score) + intercept), the
                   # scores first conditioned on some model having failed when `conditioned`
  exact: {slope: 0.634945932926, intercept: -1.48466201656}
  paper: {slope: 0.748323314884, intercept: -0.983945351776, conditioned: true}
  flat: {slope: 1.0619094998, intercept: -1.51440956401, conditioned: true}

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
    prior: 0.0701754385965
    onset: 0.039603960396
    recovery: 0.0833333333333
    tick_onset: 0.146245059289
    evidence_weight: 1
    cpt:
      success: {unobserved: 0.513231530085, detected: 0.420864110791, displaced: 0.027984004797, unrecognised: 0.0126401181088, missing: 0.0252802362176}
      failure: {unobserved: 0.513231530085, detected: 0.064553524684, displaced: 0.000581563285442, unrecognised: 0.419888692089, missing: 0.00174468985632}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.032, pose: 0.272, held: 0.264, grip: 0.104, still: 0.208, seen: 0.12}
      failure: {effect: 0.209302325581, pose: 0.0232558139535, held: 0.0232558139535, grip: 0.0232558139535, still: 0.0697674418605, seen: 0.651162790698}
    by_action:  # the emissions within these actions
      move-to-obj:
        onset: 0.269801980198
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.00111001249385, detected: 0.973802662134, displaced: 0.0147044750139, unrecognised: 0.00282369548188, missing: 0.00755915487616}
          failure: {unobserved: 0.00111001249385, detected: 0.114020470152, displaced: 3.21183822248e-05, unrecognised: 0.873695510852, missing: 0.0111418881192}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.978743844056, detected: 0.0197018073961, displaced: 3.67923189752e-06, unrecognised: 1.30445494548e-05, missing: 0.00153762476614}
              2: {unobserved: 0.996984132699, detected: 0.0022508293616, displaced: 0.000746435175122, unrecognised: 6.4204230451e-06, missing: 1.21823411625e-05}
              4: {unobserved: 0.986398385367, detected: 0.00182082706305, displaced: 1.10077312803e-06, unrecognised: 0.0117722815956, missing: 7.40520104311e-06}
              8: {unobserved: 0.983316152439, detected: 0.0130299745432, displaced: 0.00130303776645, unrecognised: 2.24596126385e-06, missing: 0.00234858928988}
              16: {unobserved: 0.982701832306, detected: 0.00537539325733, displaced: 0.000503992986987, unrecognised: 0.00201578638846, missing: 0.0094029950612}
              32: {unobserved: 0.999147777677, detected: 2.41071585828e-06, displaced: 0.000106121128385, unrecognised: 9.1279532498e-07, missing: 0.000742777683667}
            detected:
              1: {unobserved: 0.000500878851774, detected: 0.936340617275, displaced: 0.00628970245844, unrecognised: 0.000743432207096, missing: 0.0561253692079}
              2: {unobserved: 0.00182362491442, detected: 0.982498042215, displaced: 0.00512653325728, unrecognised: 0.00181867517045, missing: 0.00873312444266}
              4: {unobserved: 6.4910544585e-05, detected: 0.986766611013, displaced: 0.00936111856922, unrecognised: 0.00377755985421, missing: 2.98000189595e-05}
              8: {unobserved: 0.000167939275929, detected: 0.992301857839, displaced: 0.00482265909596, unrecognised: 0.00270242205455, missing: 5.12173503383e-06}
              16: {unobserved: 2.00372920103e-05, detected: 0.996985830658, displaced: 5.60075603862e-07, unrecognised: 0.00299356012395, missing: 1.18502618959e-08}
              32: {unobserved: 4.88119076224e-05, detected: 0.996819213621, displaced: 1.0862742385e-08, unrecognised: 0.00313193387883, missing: 2.97296107379e-08}
            displaced:
              1: {unobserved: 0.0068953978762, detected: 0.0229019646418, displaced: 0.934519093214, unrecognised: 1.1215254874e-05, missing: 0.0356723290135}
              2: {unobserved: 0.00533085587532, detected: 0.0337180854696, displaced: 0.958824370873, unrecognised: 8.53774039027e-06, missing: 0.00211815004166}
              4: {unobserved: 0.0016469025757, detected: 0.00101314573489, displaced: 0.993633200813, unrecognised: 7.6007046746e-06, missing: 0.00369915017221}
              8: {unobserved: 0.00167405282305, detected: 0.00189054868954, displaced: 0.942854560687, unrecognised: 3.84895319061e-06, missing: 0.0535769888476}
              16: {unobserved: 0.000153544540829, detected: 0.000135175378561, displaced: 0.709302309283, unrecognised: 0.0725865527001, missing: 0.217822418098}
              32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
            unrecognised:
              1: {unobserved: 0.0133243600227, detected: 0.867616262865, displaced: 0.0308363077029, unrecognised: 0.0348275392689, missing: 0.0533955301407}
              2: {unobserved: 0.0101544642675, detected: 0.328832273254, displaced: 0.0210554937645, unrecognised: 0.593966223935, missing: 0.0459915447786}
              4: {unobserved: 0.0214054599695, detected: 0.168657510223, displaced: 0.00058528053597, unrecognised: 0.80232838284, missing: 0.00702336643164}
              8: {unobserved: 0.00932362906262, detected: 0.0941340881359, displaced: 0.00051822436846, unrecognised: 0.889805366012, missing: 0.00621869242152}
              16: {unobserved: 0.00257056700776, detected: 0.0468343806341, displaced: 0.000965657332661, unrecognised: 0.938041507034, missing: 0.0115878879919}
              32: {unobserved: 0.00662724306688, detected: 0.377871205578, displaced: 0.00779115887791, unrecognised: 0.514216485942, missing: 0.0934939065349}
            missing:
              1: {unobserved: 0.00445833473356, detected: 0.679921552042, displaced: 0.0369569483835, unrecognised: 0.00803712545881, missing: 0.270626039382}
              2: {unobserved: 0.00172914552095, detected: 0.334765964911, displaced: 0.00296358620266, unrecognised: 0.0215428094455, missing: 0.638998493919}
              4: {unobserved: 0.0106315702646, detected: 0.302535843552, displaced: 0.00971094702487, unrecognised: 0.0389304980202, missing: 0.638191141138}
              8: {unobserved: 0.000867840317382, detected: 0.034370949135, displaced: 0.00744107714384, unrecognised: 0.00193285617886, missing: 0.955387277225}
              16: {unobserved: 0.000686846882206, detected: 0.00503735862149, displaced: 0.000354387038697, unrecognised: 0.00151880159442, missing: 0.992402605863}
              32: {unobserved: 0.00273277376537, detected: 0.0218095249892, displaced: 0.00153433844145, unrecognised: 0.00657573617765, missing: 0.967347626626}
          failure:
            unobserved:
              1: {unobserved: 0.978743844056, detected: 0.000145113533321, displaced: 0.000145113533321, unrecognised: 0.000435340599962, missing: 0.020530588277}
              2: {unobserved: 0.996984132699, detected: 0.000430838185847, displaced: 0.000430838185847, unrecognised: 0.00129251455754, missing: 0.000861676371694}
              4: {unobserved: 0.986398385367, detected: 0.00194308780468, displaced: 0.00194308780468, unrecognised: 0.00582926341405, missing: 0.00388617560937}
              8: {unobserved: 0.983316152439, detected: 0.000113898866538, displaced: 0.000113898866538, unrecognised: 0.0162282520947, missing: 0.000227797733076}
              16: {unobserved: 0.982701832306, detected: 0.000118092765254, displaced: 0.000118092765254, unrecognised: 0.016825796633, missing: 0.000236185530507}
              32: {unobserved: 0.999147777677, detected: 0.000121746046176, displaced: 0.000121746046176, unrecognised: 0.000365238138529, missing: 0.000243492092353}
            detected:
              1: {unobserved: 0.000500878851774, detected: 0.189849978379, displaced: 0.000181046679193, unrecognised: 0.726498973466, missing: 0.0829691226238}
              2: {unobserved: 0.00182362491442, detected: 0.459927787726, displaced: 0.000468337547652, unrecognised: 0.536843574716, missing: 0.000936675095304}
              4: {unobserved: 6.4910544585e-05, detected: 0.135695206132, displaced: 0.000386485739807, unrecognised: 0.863080426104, missing: 0.000772971479614}
              8: {unobserved: 0.000167939275929, detected: 0.312318815071, displaced: 0.000973069354258, unrecognised: 0.68459403759, missing: 0.00194613870852}
              16: {unobserved: 2.00372920103e-05, detected: 0.316895058605, displaced: 0.00704211241344, unrecognised: 0.661958566863, missing: 0.0140842248269}
              32: {unobserved: 4.88119076224e-05, detected: 0.316885939888, displaced: 0.0070419097753, unrecognised: 0.661939518878, missing: 0.0140838195506}
            displaced:
              1: {unobserved: 0.0068953978762, detected: 0.131702044009, displaced: 0.00118650490098, unrecognised: 0.856656538511, missing: 0.00355951470295}
              2: {unobserved: 0.00533085587532, detected: 0.131909528074, displaced: 0.00118837412679, unrecognised: 0.858006119544, missing: 0.00356512238038}
              4: {unobserved: 0.0016469025757, detected: 0.13239808102, displaced: 0.00119277550469, unrecognised: 0.861183914385, missing: 0.00357832651407}
              8: {unobserved: 0.00167405282305, detected: 0.13239448045, displaced: 0.00119274306712, unrecognised: 0.861160494458, missing: 0.00357822920135}
              16: {unobserved: 0.000153544540829, detected: 0.132596124918, displaced: 0.00119455968394, unrecognised: 0.862472091806, missing: 0.00358367905182}
              32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
            unrecognised:
              1: {unobserved: 0.0133243600227, detected: 0.0654778791323, displaced: 8.7580002652e-06, unrecognised: 0.921180244845, missing: 8.7580002652e-06}
              2: {unobserved: 0.0101544642675, detected: 0.0952912508908, displaced: 8.55033606279e-06, unrecognised: 0.89453718417, missing: 8.55033606279e-06}
              4: {unobserved: 0.0214054599695, detected: 0.0449202448595, displaced: 3.42866248929e-05, unrecognised: 0.933605721921, missing: 3.42866248929e-05}
              8: {unobserved: 0.00932362906262, detected: 0.146569585628, displaced: 3.53312324671e-05, unrecognised: 0.844036122844, missing: 3.53312324671e-05}
              16: {unobserved: 0.00257056700776, detected: 0.00354498544682, displaced: 5.71771846262e-05, unrecognised: 0.993770093176, missing: 5.71771846262e-05}
              32: {unobserved: 0.00662724306688, detected: 0.00755431919616, displaced: 0.000121843858003, unrecognised: 0.985574750021, missing: 0.000121843858003}
            missing:
              1: {unobserved: 0.00445833473356, detected: 0.137309128876, displaced: 0.137309128876, unrecognised: 0.583614278639, missing: 0.137309128876}
              2: {unobserved: 0.00172914552095, detected: 0.199654170896, displaced: 0.199654170896, unrecognised: 0.399308341792, missing: 0.199654170896}
              4: {unobserved: 0.0106315702646, detected: 0.197873685947, displaced: 0.197873685947, unrecognised: 0.395747371894, missing: 0.197873685947}
              8: {unobserved: 0.000867840317382, detected: 0.199826431937, displaced: 0.199826431937, unrecognised: 0.399652863873, missing: 0.199826431937}
              16: {unobserved: 0.000686846882206, detected: 0.199862630624, displaced: 0.199862630624, unrecognised: 0.399725261247, missing: 0.199862630624}
              32: {unobserved: 0.00273277376537, detected: 0.199453445247, displaced: 0.199453445247, unrecognised: 0.398906890494, missing: 0.199453445247}
        detection:
          success: {effect: 0.00331034482759, pose: 0.597103448276, held: 0.0273103448276, grip: 0.0107586206897, still: 0.228413793103, seen: 0.133103448276}
          failure: {effect: 0.0448504983389, pose: 0.00498338870432, held: 0.00498338870432, grip: 0.00498338870432, still: 0.0506644518272, seen: 0.889534883721}
      observe:
        onset: 0.000553901544001
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.276668106315, detected: 0.430924150133, displaced: 0.18803003039, unrecognised: 0.0069680197679, missing: 0.0974096933933}
          failure: {unobserved: 0.276668106315, detected: 0.0960075528094, displaced: 3.16081964715e-06, unrecognised: 0.626224689621, missing: 0.00109649043427}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.886864493085, detected: 0.11305513296, displaced: 1.90249748064e-07, unrecognised: 6.74521834044e-07, missing: 7.95091835802e-05}
              2: {unobserved: 0.980871135509, detected: 0.0143463321321, displaced: 0.00478200098812, unrecognised: 1.83393468062e-07, missing: 3.47977349656e-07}
              4: {unobserved: 0.994673276443, detected: 0.00259922523453, displaced: 1.4176719685e-08, unrecognised: 0.00272738877502, missing: 9.5370659699e-08}
              8: {unobserved: 0.941551549042, detected: 0.0379299094054, displaced: 0.00789094057397, unrecognised: 1.76996835084e-08, missing: 0.012627583279}
              16: {unobserved: 0.865751978332, detected: 0.122197878068, displaced: 0.00788682956297, unrecognised: 3.96953937027e-05, missing: 0.00412361864286}
              32: {unobserved: 0.999918835969, detected: 2.29591986503e-07, displaced: 1.01067741319e-05, unrecognised: 8.69328880933e-08, missing: 7.07407317777e-05}
            detected:
              1: {unobserved: 0.0587910463663, detected: 0.873254077685, displaced: 0.0553920197167, unrecognised: 0.00975754121887, missing: 0.00280531501322}
              2: {unobserved: 0.0169882777952, detected: 0.95324687611, displaced: 0.0286417830605, unrecognised: 0.000355736059471, missing: 0.000767326974821}
              4: {unobserved: 0.00279535945825, detected: 0.980716686301, displaced: 0.0135725496179, unrecognised: 0.00282929548815, missing: 8.61091351394e-05}
              8: {unobserved: 0.000553904980257, detected: 0.994004891733, displaced: 0.0035641580584, unrecognised: 0.00186010594816, missing: 1.69392802769e-05}
              16: {unobserved: 9.21440949022e-05, detected: 0.997099114038, displaced: 2.58938800336e-06, unrecognised: 0.00280609769195, missing: 5.4787114058e-08}
              32: {unobserved: 0.000462786314041, detected: 0.999442158638, displaced: 1.04954078118e-07, unrecognised: 9.46628514362e-05, missing: 2.87242740113e-07}
            displaced:
              1: {unobserved: 0.0175281266569, detected: 0.19029239468, displaced: 0.759648292137, unrecognised: 5.53655498439e-06, missing: 0.0325256499715}
              2: {unobserved: 0.0221323423501, detected: 0.0440318500742, displaced: 0.911996908961, unrecognised: 3.15284542213e-06, missing: 0.0218357457697}
              4: {unobserved: 0.000370825745521, detected: 0.00704943095078, displaced: 0.964450746749, unrecognised: 1.5104889802e-06, missing: 0.0281274860655}
              8: {unobserved: 0.000318867204391, detected: 0.0180227878747, displaced: 0.967982689745, unrecognised: 6.64581730917e-07, missing: 0.0136749905942}
              16: {unobserved: 1.00946237915e-05, detected: 6.66387087862e-06, displaced: 0.999751107867, unrecognised: 5.72599245768e-05, missing: 0.000174873713781}
              32: {unobserved: 2.5456068611e-05, detected: 1.71403640344e-05, displaced: 0.999944548294, unrecognised: 1.22431171674e-06, missing: 1.16309613091e-05}
            unrecognised:
              1: {unobserved: 0.00874411126488, detected: 0.558311542698, displaced: 0.00133012298111, unrecognised: 0.229926746076, missing: 0.20168747698}
              2: {unobserved: 0.0126910545764, detected: 0.419792953608, displaced: 0.100549884865, unrecognised: 0.446513368995, missing: 0.020452737956}
              4: {unobserved: 0.0126182178599, detected: 0.0932594869254, displaced: 0.000323631971205, unrecognised: 0.889915079589, missing: 0.00388358365446}
              8: {unobserved: 0.00806623868931, detected: 0.163957309777, displaced: 0.000171557428963, unrecognised: 0.825746204957, missing: 0.00205868914756}
              16: {unobserved: 0.000179759930613, detected: 0.0137827621184, displaced: 0.000284180662235, unrecognised: 0.982343129342, missing: 0.00341016794683}
              32: {unobserved: 0.0010355067292, detected: 0.379998258225, displaced: 0.0078350156335, unrecognised: 0.517111031811, missing: 0.094020187602}
            missing:
              1: {unobserved: 0.0304970259099, detected: 0.076597975344, displaced: 0.111139121482, unrecognised: 0.0664827058187, missing: 0.715283171446}
              2: {unobserved: 0.000802817563299, detected: 0.0202813600938, displaced: 0.0404221449091, unrecognised: 0.0284739476758, missing: 0.910019729758}
              4: {unobserved: 0.00128513486715, detected: 0.00949239375508, displaced: 0.012298568826, unrecognised: 0.00271686707829, missing: 0.974207035474}
              8: {unobserved: 6.3346008568e-05, detected: 0.00130189021611, displaced: 0.00785737710334, unrecognised: 7.32120180483e-05, missing: 0.990704174654}
              16: {unobserved: 3.67297797971e-05, detected: 0.000138386501394, displaced: 9.73573376643e-06, unrecognised: 4.17245732847e-05, missing: 0.999773423412}
              32: {unobserved: 0.000581441226675, detected: 0.00259570684664, displaced: 0.000182612541975, unrecognised: 0.000782625179893, missing: 0.995857614205}
          failure:
            unobserved:
              1: {unobserved: 0.886864493085, detected: 8.7362955305e-05, displaced: 8.7362955305e-05, unrecognised: 0.000262088865915, missing: 0.112698692139}
              2: {unobserved: 0.980871135509, detected: 0.00273269492729, displaced: 0.00273269492729, unrecognised: 0.00819808478188, missing: 0.00546538985459}
              4: {unobserved: 0.994673276443, detected: 0.000760960508132, displaced: 0.000760960508132, unrecognised: 0.0022828815244, missing: 0.00152192101626}
              8: {unobserved: 0.941551549042, detected: 3.07231590632e-05, displaced: 3.07231590632e-05, unrecognised: 0.0583255583218, missing: 6.14463181263e-05}
              16: {unobserved: 0.865751978332, detected: 7.29583699523e-05, displaced: 7.29583699523e-05, unrecognised: 0.133956188188, missing: 0.000145916739905}
              32: {unobserved: 0.999918835969, detected: 1.15948615406e-05, displaced: 1.15948615406e-05, unrecognised: 3.47845846219e-05, missing: 2.31897230812e-05}
            detected:
              1: {unobserved: 0.0587910463663, detected: 0.294802326269, displaced: 3.73730724154e-05, unrecognised: 0.645217869168, missing: 0.00115138512354}
              2: {unobserved: 0.0169882777952, detected: 0.463569377155, displaced: 0.000137859173535, unrecognised: 0.519028767529, missing: 0.00027571834707}
              4: {unobserved: 0.00279535945825, detected: 0.430602947006, displaced: 0.000514286362022, unrecognised: 0.565058834449, missing: 0.00102857272404}
              8: {unobserved: 0.000553904980257, detected: 0.286238083481, displaced: 0.00217798019174, unrecognised: 0.706674070964, missing: 0.00435596038347}
              16: {unobserved: 9.21440949022e-05, detected: 0.316872207857, displaced: 0.00704160461905, unrecognised: 0.661910834191, missing: 0.0140832092381}
              32: {unobserved: 0.000462786314041, detected: 0.316754750816, displaced: 0.00703899446258, unrecognised: 0.661665479482, missing: 0.0140779889252}
            displaced:
              1: {unobserved: 0.0175281266569, detected: 0.130291968866, displaced: 0.00117380152132, unrecognised: 0.847484698392, missing: 0.00352140456395}
              2: {unobserved: 0.0221323423501, detected: 0.129681373954, displaced: 0.00116830066625, unrecognised: 0.843513081031, missing: 0.00350490199875}
              4: {unobserved: 0.000370825745521, detected: 0.132567309847, displaced: 0.00119430008872, unrecognised: 0.862284664052, missing: 0.00358290026615}
              8: {unobserved: 0.000318867204391, detected: 0.132574200407, displaced: 0.00119436216583, unrecognised: 0.862329483726, missing: 0.00358308649748}
              16: {unobserved: 1.00946237915e-05, detected: 0.132615148742, displaced: 0.00119473106974, unrecognised: 0.862595832356, missing: 0.00358419320923}
              32: {unobserved: 2.5456068611e-05, detected: 0.132613111561, displaced: 0.00119471271676, unrecognised: 0.862582581504, missing: 0.00358413815029}
            unrecognised:
              1: {unobserved: 0.00874411126488, detected: 0.279016180973, displaced: 3.19031409211e-06, unrecognised: 0.712233327133, missing: 3.19031409211e-06}
              2: {unobserved: 0.0126910545764, detected: 0.208086491917, displaced: 2.62025977514e-06, unrecognised: 0.779217212987, missing: 2.62025977514e-06}
              4: {unobserved: 0.0126182178599, detected: 0.0787590841283, displaced: 3.29743013487e-06, unrecognised: 0.908616103151, missing: 3.29743013487e-06}
              8: {unobserved: 0.00806623868931, detected: 0.0256143971734, displaced: 2.28457839239e-06, unrecognised: 0.966314794981, missing: 2.28457839239e-06}
              16: {unobserved: 0.000179759930613, detected: 0.000140663086682, displaced: 2.26875946261e-06, unrecognised: 0.999675039464, missing: 2.26875946261e-06}
              32: {unobserved: 0.0010355067292, detected: 0.000639892997817, displaced: 1.03208548035e-05, unrecognised: 0.998303958563, missing: 1.03208548035e-05}
            missing:
              1: {unobserved: 0.0304970259099, detected: 0.161234188581, displaced: 0.161234188581, unrecognised: 0.485800408346, missing: 0.161234188581}
              2: {unobserved: 0.000802817563299, detected: 0.199839436487, displaced: 0.199839436487, unrecognised: 0.399678872975, missing: 0.199839436487}
              4: {unobserved: 0.00128513486715, detected: 0.199742973027, displaced: 0.199742973027, unrecognised: 0.399485946053, missing: 0.199742973027}
              8: {unobserved: 6.3346008568e-05, detected: 0.199987330798, displaced: 0.199987330798, unrecognised: 0.399974661597, missing: 0.199987330798}
              16: {unobserved: 3.67297797971e-05, detected: 0.199992654044, displaced: 0.199992654044, unrecognised: 0.399985308088, missing: 0.199992654044}
              32: {unobserved: 0.000581441226675, detected: 0.199883711755, displaced: 0.199883711755, unrecognised: 0.399767423509, missing: 0.199883711755}
      pick-up:
        onset: 0.0701358507944
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.746681209095, detected: 0.2420531119, displaced: 0.00450692277909, unrecognised: 0.00458104390743, missing: 0.00217771231854}
          failure: {unobserved: 0.746681209095, detected: 0.0397990013171, displaced: 9.39141216915e-06, unrecognised: 0.21348222394, missing: 2.81742365075e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.994320932709, detected: 0.000595392770308, displaced: 1.11187163087e-07, unrecognised: 3.94209032764e-07, missing: 0.00508316912455}
              2: {unobserved: 0.999915244947, detected: 6.32551577031e-05, displaced: 2.09771009402e-05, unrecognised: 1.80433434523e-07, missing: 3.42360875761e-07}
              4: {unobserved: 0.999838268554, detected: 2.16507379673e-05, displaced: 1.30888600241e-08, unrecognised: 0.000139979567129, missing: 8.80523310714e-08}
              8: {unobserved: 0.999899008187, detected: 7.88739379131e-05, displaced: 7.88763781144e-06, unrecognised: 1.35954071662e-08, missing: 1.42166421906e-05}
              16: {unobserved: 0.999943414564, detected: 1.75838837335e-05, displaced: 1.64865223091e-06, unrecognised: 6.59400192498e-06, missing: 3.07588978123e-05}
              32: {unobserved: 0.997487128264, detected: 3.7841217695e-09, displaced: 0.000314108328683, unrecognised: 1.43282280593e-09, missing: 0.00219875819056}
            detected:
              1: {unobserved: 0.0245828637833, detected: 0.968504165795, displaced: 0.000238637024467, unrecognised: 0.00518393922731, missing: 0.00149039416958}
              2: {unobserved: 0.0243293310278, detected: 0.966100487169, displaced: 0.00231032130038, unrecognised: 0.00689748876543, missing: 0.000362371736999}
              4: {unobserved: 0.00129458606107, detected: 0.98877048401, displaced: 0.00493920360787, unrecognised: 0.00495662501661, missing: 3.91013048557e-05}
              8: {unobserved: 0.115033326342, detected: 0.851904335718, displaced: 0.000956096636284, unrecognised: 0.0283267573785, missing: 0.00377948392536}
              16: {unobserved: 0.0409168780886, detected: 0.928623555101, displaced: 4.07400949487e-06, unrecognised: 0.0304554066019, missing: 8.61992187262e-08}
              32: {unobserved: 0.0109680356428, detected: 0.984620411079, displaced: 4.87097230393e-06, unrecognised: 0.00439335122393, missing: 1.3331082095e-05}
            displaced:
              1: {unobserved: 0.0701125066275, detected: 0.0593855533029, displaced: 0.777973327205, unrecognised: 2.90815275696e-05, missing: 0.0924995313375}
              2: {unobserved: 0.0606617117506, detected: 0.0123621459836, displaced: 0.921932059702, unrecognised: 2.02498306517e-05, missing: 0.005023832733}
              4: {unobserved: 0.0406151802913, detected: 0.00141233426047, displaced: 0.95280524141, unrecognised: 1.05954506305e-05, missing: 0.00515664858754}
              8: {unobserved: 0.0987456344864, detected: 0.00476247962141, displaced: 0.890606657629, unrecognised: 9.69589476083e-06, missing: 0.00587553236867}
              16: {unobserved: 0.000153544540829, detected: 0.000135175378561, displaced: 0.995002492499, unrecognised: 0.00116150689622, missing: 0.00354728068585}
              32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
            unrecognised:
              1: {unobserved: 0.327081451664, detected: 0.546531786172, displaced: 0.000388294565807, unrecognised: 0.109737464013, missing: 0.0162610035857}
              2: {unobserved: 0.148479216253, detected: 0.38046097241, displaced: 0.0150048380015, unrecognised: 0.423279884489, missing: 0.0327750888466}
              4: {unobserved: 0.143322547986, detected: 0.147645506091, displaced: 0.000512364025915, unrecognised: 0.702371213586, missing: 0.00614836831097}
              8: {unobserved: 0.101927925256, detected: 0.085334826101, displaced: 0.000469782915409, unrecognised: 0.806630070743, missing: 0.00563739498491}
              16: {unobserved: 0.00257056700776, detected: 0.0468343806341, displaced: 0.000965657332661, unrecognised: 0.938041507034, missing: 0.0115878879919}
              32: {unobserved: 0.00662724306688, detected: 0.377871205578, displaced: 0.00779115887791, unrecognised: 0.514216485942, missing: 0.0934939065349}
            missing:
              1: {unobserved: 0.376403413101, detected: 0.129031267675, displaced: 0.0077964979162, unrecognised: 0.0323099492421, missing: 0.454458872066}
              2: {unobserved: 0.0614681049144, detected: 0.0884645644857, displaced: 0.00532436836941, unrecognised: 0.0387037343798, missing: 0.806039227851}
              4: {unobserved: 0.124526310171, detected: 0.0719328593565, displaced: 0.0931979060782, unrecognised: 0.020588275463, missing: 0.689754648931}
              8: {unobserved: 0.000867840317382, detected: 0.034370949135, displaced: 0.00744107714384, unrecognised: 0.00193285617886, missing: 0.955387277225}
              16: {unobserved: 0.000686846882206, detected: 0.00503735862149, displaced: 0.000354387038697, unrecognised: 0.00151880159442, missing: 0.992402605863}
              32: {unobserved: 0.00273277376537, detected: 0.0218095249892, displaced: 0.00153433844145, unrecognised: 0.00657573617765, missing: 0.967347626626}
          failure:
            unobserved:
              1: {unobserved: 0.994320932709, detected: 3.87703930455e-05, displaced: 3.87703930455e-05, unrecognised: 0.000116311179137, missing: 0.00548521532583}
              2: {unobserved: 0.999915244947, detected: 1.21078647077e-05, displaced: 1.21078647077e-05, unrecognised: 3.6323594123e-05, missing: 2.42157294153e-05}
              4: {unobserved: 0.999838268554, detected: 2.31044923268e-05, displaced: 2.31044923268e-05, unrecognised: 6.93134769804e-05, missing: 4.62089846536e-05}
              8: {unobserved: 0.999899008187, detected: 6.89460451199e-07, displaced: 6.89460451199e-07, unrecognised: 9.82339715174e-05, missing: 1.3789209024e-06}
              16: {unobserved: 0.999943414564, detected: 3.8630279769e-07, displaced: 3.8630279769e-07, unrecognised: 5.50402245109e-05, missing: 7.7260559538e-07}
              32: {unobserved: 0.997487128264, detected: 0.0003589816766, displaced: 0.0003589816766, unrecognised: 0.0010769450298, missing: 0.0007179633532}
            detected:
              1: {unobserved: 0.0245828637833, detected: 0.308591069312, displaced: 0.000209059601775, unrecognised: 0.660176324216, missing: 0.00644068308706}
              2: {unobserved: 0.0243293310278, detected: 0.404389402609, displaced: 0.000411783645538, unrecognised: 0.570045915427, missing: 0.000823567291076}
              4: {unobserved: 0.00129458606107, detected: 0.116909046176, displaced: 0.00061843746186, unrecognised: 0.879941055377, missing: 0.00123687492372}
              8: {unobserved: 0.115033326342, detected: 0.214609268066, displaced: 0.00094878789886, unrecognised: 0.667511041895, missing: 0.00189757579772}
              16: {unobserved: 0.0409168780886, detected: 0.303934792155, displaced: 0.00675410649233, unrecognised: 0.634886010279, missing: 0.0135082129847}
              32: {unobserved: 0.0109680356428, detected: 0.313425622508, displaced: 0.0069650138335, unrecognised: 0.654711300349, missing: 0.013930027667}
            displaced:
              1: {unobserved: 0.0701125066275, detected: 0.1233184131, displaced: 0.00111097669459, unrecognised: 0.802125173495, missing: 0.00333293008377}
              2: {unobserved: 0.0606617117506, detected: 0.12457174432, displaced: 0.00112226796685, unrecognised: 0.810277472062, missing: 0.00336680390054}
              4: {unobserved: 0.0406151802913, detected: 0.127230244908, displaced: 0.00114621842259, unrecognised: 0.827569701111, missing: 0.00343865526777}
              8: {unobserved: 0.0987456344864, detected: 0.119521188258, displaced: 0.00107676746178, unrecognised: 0.777426107408, missing: 0.00323030238535}
              16: {unobserved: 0.000153544540829, detected: 0.132596124918, displaced: 0.00119455968394, unrecognised: 0.862472091806, missing: 0.00358367905182}
              32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
            unrecognised:
              1: {unobserved: 0.327081451664, detected: 0.123574977916, displaced: 8.18725351206e-06, unrecognised: 0.549327195913, missing: 8.18725351206e-06}
              2: {unobserved: 0.148479216253, detected: 0.0608844125706, displaced: 8.54053947332e-06, unrecognised: 0.790619290098, missing: 8.54053947332e-06}
              4: {unobserved: 0.143322547986, detected: 0.0988662757917, displaced: 1.2740341365e-05, unrecognised: 0.75778569554, missing: 1.2740341365e-05}
              8: {unobserved: 0.101927925256, detected: 0.0317501486405, displaced: 5.14815696497e-05, unrecognised: 0.866218962964, missing: 5.14815696497e-05}
              16: {unobserved: 0.00257056700776, detected: 0.00354498544682, displaced: 5.71771846262e-05, unrecognised: 0.993770093176, missing: 5.71771846262e-05}
              32: {unobserved: 0.00662724306688, detected: 0.00755431919616, displaced: 0.000121843858003, unrecognised: 0.985574750021, missing: 0.000121843858003}
            missing:
              1: {unobserved: 0.376403413101, detected: 0.10370787133, displaced: 0.10370787133, unrecognised: 0.31247297291, missing: 0.10370787133}
              2: {unobserved: 0.0614681049144, detected: 0.187706379017, displaced: 0.187706379017, unrecognised: 0.375412758034, missing: 0.187706379017}
              4: {unobserved: 0.124526310171, detected: 0.175094737966, displaced: 0.175094737966, unrecognised: 0.350189475932, missing: 0.175094737966}
              8: {unobserved: 0.000867840317382, detected: 0.199826431937, displaced: 0.199826431937, unrecognised: 0.399652863873, missing: 0.199826431937}
              16: {unobserved: 0.000686846882206, detected: 0.199862630624, displaced: 0.199862630624, unrecognised: 0.399725261247, missing: 0.199862630624}
              32: {unobserved: 0.00273277376537, detected: 0.199453445247, displaced: 0.199453445247, unrecognised: 0.398906890494, missing: 0.199453445247}
        detection:
          success: {effect: 0.0248333333333, pose: 0.034, held: 0.616333333333, grip: 0.138, still: 0.171833333333, seen: 0.015}
          failure: {effect: 0.125581395349, pose: 0.0139534883721, held: 0.0139534883721, grip: 0.0139534883721, still: 0.141860465116, seen: 0.690697674419}
      put-down:
        onset: 0.00208441896821
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.99844482917, detected: 0.0013446137725, displaced: 8.94057661245e-05, unrecognised: 4.03837639258e-05, missing: 8.07675278516e-05}
          failure: {unobserved: 0.99844482917, detected: 0.00020624129292, displaced: 1.85802966595e-06, unrecognised: 0.00134149741881, missing: 5.57408899784e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.995525019801, detected: 0.0041477489255, displaced: 7.74575136319e-07, unrecognised: 2.74622093786e-06, missing: 0.000323710477081}
              2: {unobserved: 0.999652015311, detected: 0.000259711080185, displaced: 8.6127135591e-05, unrecognised: 7.40818043665e-07, missing: 1.40565474952e-06}
              4: {unobserved: 0.999313049766, detected: 9.19609627805e-05, displaced: 5.55946024257e-08, unrecognised: 0.000594559676543, missing: 3.74000052682e-07}
              8: {unobserved: 0.99956777597, detected: 0.000337564107338, displaced: 3.37574550893e-05, unrecognised: 5.81855249702e-08, missing: 6.08442821212e-05}
              16: {unobserved: 0.999772989925, detected: 7.05432186001e-05, displaced: 6.61408119405e-06, unrecognised: 2.64538896123e-05, missing: 0.000123398885318}
              32: {unobserved: 0.99999475878, detected: 1.48260507891e-08, displaced: 6.52651466086e-07, unrecognised: 5.61374738615e-09, missing: 4.56812843588e-06}
            detected:
              1: {unobserved: 0.0170298809603, detected: 0.851410136497, displaced: 0.0114455122536, unrecognised: 0.0486321646049, missing: 0.0714823056845}
              2: {unobserved: 0.00941749486547, detected: 0.937307198024, displaced: 0.0059877395984, unrecognised: 0.0149785830494, missing: 0.0323089844631}
              4: {unobserved: 0.00706226725085, detected: 0.969525684802, displaced: 0.00708799169342, unrecognised: 0.00993472790981, missing: 0.00638932834401}
              8: {unobserved: 0.0315725838747, detected: 0.953402572236, displaced: 0.00286047734525, unrecognised: 0.0102497021478, missing: 0.00191466439659}
              16: {unobserved: 0.00672651892786, detected: 0.985987274384, displaced: 0.000375478441041, unrecognised: 0.00690278375211, missing: 7.94449505016e-06}
              32: {unobserved: 0.0109680356428, detected: 0.984620411079, displaced: 4.87097230393e-06, unrecognised: 0.00439335122393, missing: 1.3331082095e-05}
            displaced:
              1: {unobserved: 0.0262025119295, detected: 0.151598207593, displaced: 0.785994158504, unrecognised: 7.423871983e-05, missing: 0.0361308832537}
              2: {unobserved: 0.0213234235013, detected: 0.03656872706, displaced: 0.927186841486, unrecognised: 5.99014549006e-05, missing: 0.0148611064981}
              4: {unobserved: 0.00559946875736, detected: 0.0058802563939, displaced: 0.967006444416, unrecognised: 4.41141789592e-05, missing: 0.021469716254}
              8: {unobserved: 0.00736583242143, detected: 0.0147570584089, displaced: 0.959641092612, unrecognised: 3.00437790156e-05, missing: 0.018205972779}
              16: {unobserved: 0.000291734627574, detected: 0.000378509742737, displaced: 0.986144499592, unrecognised: 0.00325237984281, missing: 0.0099328761947}
              32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
            unrecognised:
              1: {unobserved: 0.0839434681428, detected: 0.529782298989, displaced: 0.00364455762843, unrecognised: 0.230002855596, missing: 0.152626819644}
              2: {unobserved: 0.0345251785093, detected: 0.320736184444, displaced: 0.0205370922532, unrecognised: 0.579342345168, missing: 0.0448591996249}
              4: {unobserved: 0.0299676439574, detected: 0.167181846325, displaced: 0.000580159641229, unrecognised: 0.795308434382, missing: 0.00696191569475}
              8: {unobserved: 0.0121207177814, detected: 0.0938683087111, displaced: 0.00051676120695, unrecognised: 0.887293077817, missing: 0.0062011344834}
              16: {unobserved: 0.00257056700776, detected: 0.0468343806341, displaced: 0.000965657332661, unrecognised: 0.938041507034, missing: 0.0115878879919}
              32: {unobserved: 0.00662724306688, detected: 0.377871205578, displaced: 0.00779115887791, unrecognised: 0.514216485942, missing: 0.0934939065349}
            missing:
              1: {unobserved: 0.0280875088215, detected: 0.366634647701, displaced: 0.0221532836058, unrecognised: 0.0918067928114, missing: 0.49131776706}
              2: {unobserved: 0.00449577835447, detected: 0.206944831403, displaced: 0.0124552754082, unrecognised: 0.0905395039522, missing: 0.685564610882}
              4: {unobserved: 0.0116947272911, detected: 0.163368111688, displaced: 0.011663571634, unrecognised: 0.0467584316178, missing: 0.76651515777}
              8: {unobserved: 0.000867840317382, detected: 0.034370949135, displaced: 0.00744107714384, unrecognised: 0.00193285617886, missing: 0.955387277225}
              16: {unobserved: 0.000686846882206, detected: 0.00503735862149, displaced: 0.000354387038697, unrecognised: 0.00151880159442, missing: 0.992402605863}
              32: {unobserved: 0.00273277376537, detected: 0.0218095249892, displaced: 0.00153433844145, unrecognised: 0.00657573617765, missing: 0.967347626626}
          failure:
            unobserved:
              1: {unobserved: 0.995525019801, detected: 3.05502175412e-05, displaced: 3.05502175412e-05, unrecognised: 9.16506526236e-05, missing: 0.00432222911095}
              2: {unobserved: 0.999652015311, detected: 4.9712098367e-05, displaced: 4.9712098367e-05, unrecognised: 0.000149136295101, missing: 9.9424196734e-05}
              4: {unobserved: 0.999313049766, detected: 9.81357477112e-05, displaced: 9.81357477112e-05, unrecognised: 0.000294407243134, missing: 0.000196271495422}
              8: {unobserved: 0.99956777597, detected: 2.95074783777e-06, displaced: 2.95074783777e-06, unrecognised: 0.000420421038722, missing: 5.90149567555e-06}
              16: {unobserved: 0.999772989925, detected: 1.54977382223e-06, displaced: 1.54977382223e-06, unrecognised: 0.000220810979435, missing: 3.09954764446e-06}
              32: {unobserved: 0.99999475878, detected: 7.48745671446e-07, displaced: 7.48745671446e-07, unrecognised: 2.24623701434e-06, missing: 1.49749134289e-06}
            detected:
              1: {unobserved: 0.0170298809603, detected: 0.29062256372, displaced: 0.000467872509953, unrecognised: 0.677465522751, missing: 0.0144141600585}
              2: {unobserved: 0.00941749486547, detected: 0.425043219699, displaced: 0.000840129099681, unrecognised: 0.563018898137, missing: 0.00168025819936}
              4: {unobserved: 0.00706226725085, detected: 0.233294469192, displaced: 0.00123410500823, unrecognised: 0.755940948532, missing: 0.00246821001645}
              8: {unobserved: 0.0315725838747, detected: 0.277354435585, displaced: 0.00211038468204, unrecognised: 0.684741826494, missing: 0.00422076936408}
              16: {unobserved: 0.00672651892786, detected: 0.314769765128, displaced: 0.00699488366952, unrecognised: 0.657519064935, missing: 0.013989767339}
              32: {unobserved: 0.0109680356428, detected: 0.313425622508, displaced: 0.0069650138335, unrecognised: 0.654711300349, missing: 0.013930027667}
            displaced:
              1: {unobserved: 0.0262025119295, detected: 0.129141602361, displaced: 0.0011634378591, unrecognised: 0.840002134273, missing: 0.00349031357731}
              2: {unobserved: 0.0213234235013, detected: 0.12978864993, displaced: 0.00116926711649, unrecognised: 0.844210858103, missing: 0.00350780134946}
              4: {unobserved: 0.00559946875736, detected: 0.131873905577, displaced: 0.0011880532034, unrecognised: 0.857774412852, missing: 0.00356415961019}
              8: {unobserved: 0.00736583242143, detected: 0.131639656632, displaced: 0.00118594285254, unrecognised: 0.856250739536, missing: 0.00355782855763}
              16: {unobserved: 0.000291734627574, detected: 0.132577798634, displaced: 0.00119439458228, unrecognised: 0.86235288841, missing: 0.00358318374685}
              32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
            unrecognised:
              1: {unobserved: 0.0839434681428, detected: 0.192602004993, displaced: 5.25125204025e-05, unrecognised: 0.723349501824, missing: 5.25125204025e-05}
              2: {unobserved: 0.0345251785093, detected: 0.155035394803, displaced: 4.98024646329e-05, unrecognised: 0.810339821758, missing: 4.98024646329e-05}
              4: {unobserved: 0.0299676439574, detected: 0.081249469101, displaced: 6.20159146178e-05, unrecognised: 0.888658855112, missing: 6.20159146178e-05}
              8: {unobserved: 0.0121207177814, detected: 0.0349251635045, displaced: 5.66297266147e-05, unrecognised: 0.952840859261, missing: 5.66297266147e-05}
              16: {unobserved: 0.00257056700776, detected: 0.00354498544682, displaced: 5.71771846262e-05, unrecognised: 0.993770093176, missing: 5.71771846262e-05}
              32: {unobserved: 0.00662724306688, detected: 0.00755431919616, displaced: 0.000121843858003, unrecognised: 0.985574750021, missing: 0.000121843858003}
            missing:
              1: {unobserved: 0.0280875088215, detected: 0.161634905797, displaced: 0.161634905797, unrecognised: 0.487007773787, missing: 0.161634905797}
              2: {unobserved: 0.00449577835447, detected: 0.199100844329, displaced: 0.199100844329, unrecognised: 0.398201688658, missing: 0.199100844329}
              4: {unobserved: 0.0116947272911, detected: 0.197661054542, displaced: 0.197661054542, unrecognised: 0.395322109084, missing: 0.197661054542}
              8: {unobserved: 0.000867840317382, detected: 0.199826431937, displaced: 0.199826431937, unrecognised: 0.399652863873, missing: 0.199826431937}
              16: {unobserved: 0.000686846882206, detected: 0.199862630624, displaced: 0.199862630624, unrecognised: 0.399725261247, missing: 0.199862630624}
              32: {unobserved: 0.00273277376537, detected: 0.199453445247, displaced: 0.199453445247, unrecognised: 0.398906890494, missing: 0.199453445247}
        detection:
          success: {effect: 0.032, pose: 0.272, held: 0.264, grip: 0.104, still: 0.208, seen: 0.12}
          failure: {effect: 0.604651162791, pose: 0.0116279069767, held: 0.0116279069767, grip: 0.0116279069767, still: 0.0348837209302, seen: 0.325581395349}
      stack:
        onset: 0.0272496276176
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.664625290836, detected: 0.265257898051, displaced: 0.0028051554391, unrecognised: 0.0313959601617, missing: 0.0359156955121}
          failure: {unobserved: 0.664625290836, detected: 0.0128349681373, displaced: 0.00011563034358, unrecognised: 0.322077219653, missing: 0.000346891030739}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.998819102448, detected: 0.00109454485534, displaced: 2.04401772084e-07, unrecognised: 7.24697191935e-07, missing: 8.54235981186e-05}
              2: {unobserved: 0.999913626712, detected: 6.44628934111e-05, displaced: 2.13776183806e-05, unrecognised: 1.83878464299e-07, missing: 3.48897598926e-07}
              4: {unobserved: 0.964961374662, detected: 0.00375640737045, displaced: 6.87073644744e-09, unrecognised: 0.0312821648754, missing: 4.62213179191e-08}
              8: {unobserved: 0.978108913396, detected: 0.021068036063, displaced: 5.26612100621e-06, unrecognised: 9.07686952385e-09, missing: 0.000817775343182}
              16: {unobserved: 0.964833257917, detected: 0.000522705915237, displaced: 0.000510307595767, unrecognised: 0.00611342887833, missing: 0.0280202996935}
              32: {unobserved: 0.999998154164, detected: 5.22139020614e-09, displaced: 2.29848664457e-07, unrecognised: 1.9770312431e-09, missing: 1.60878857188e-06}
            detected:
              1: {unobserved: 0.00581849546811, detected: 0.696244002614, displaced: 0.00830641088115, unrecognised: 0.133792437326, missing: 0.15583865371}
              2: {unobserved: 0.000210682211755, detected: 0.840109564206, displaced: 6.80354410409e-05, unrecognised: 0.0478925180634, missing: 0.111719200078}
              4: {unobserved: 0.030942847042, detected: 0.903210566495, displaced: 0.00178870527591, unrecognised: 0.0329079938095, missing: 0.031149887378}
              8: {unobserved: 0.0142285873638, detected: 0.970391174867, displaced: 1.98619992118e-05, unrecognised: 0.00979220426934, missing: 0.00556817150069}
              16: {unobserved: 0.0200791355168, detected: 0.964491891434, displaced: 0.00236927670251, unrecognised: 0.0130596493337, missing: 4.70126370098e-08}
              32: {unobserved: 0.0474455139952, detected: 0.942998176439, displaced: 3.31445003527e-08, unrecognised: 0.00955618571007, missing: 9.07112641232e-08}
            displaced:
              1: {unobserved: 0.0631012559648, detected: 0.388972489508, displaced: 0.535697339673, unrecognised: 2.50754295029e-05, missing: 0.0122038394248}
              2: {unobserved: 0.0142156156675, detected: 0.0182186823854, displaced: 0.960131997615, unrecognised: 2.98431383588e-05, missing: 0.00740386119376}
              4: {unobserved: 0.00399962054097, detected: 0.00326389649226, displaced: 0.980795011204, unrecognised: 2.4486026513e-05, missing: 0.0119169857362}
              8: {unobserved: 0.00409212912302, detected: 0.00566862490828, displaced: 0.983234249795, unrecognised: 1.15407088153e-05, missing: 0.00699345546482}
              16: {unobserved: 0.000162074793097, detected: 0.000145573409482, displaced: 0.994621352403, unrecognised: 0.00125085293505, missing: 0.00382014645956}
              32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
            unrecognised:
              1: {unobserved: 0.0506515639319, detected: 0.471577516104, displaced: 8.80036145514e-05, unrecognised: 0.280824833322, missing: 0.196858083028}
              2: {unobserved: 0.0239311406642, detected: 0.303319709965, displaced: 0.0121167258539, unrecognised: 0.614214257745, missing: 0.0464181657717}
              4: {unobserved: 0.00468244436834, detected: 0.166352187279, displaced: 4.90604493273e-05, unrecognised: 0.828327582512, missing: 0.000588725391927}
              8: {unobserved: 0.00180906235543, detected: 0.0559105430312, displaced: 4.16396012547e-05, unrecognised: 0.941739079797, missing: 0.000499675215057}
              16: {unobserved: 0.000803302189925, detected: 0.00867019366432, displaced: 0.000178766879677, unrecognised: 0.98820253471, missing: 0.00214520255612}
              32: {unobserved: 0.00662724306688, detected: 0.377871205578, displaced: 0.00779115887791, unrecognised: 0.514216485942, missing: 0.0934939065349}
            missing:
              1: {unobserved: 0.00123190828164, detected: 0.357780591564, displaced: 0.0049780141514, unrecognised: 0.123060489981, missing: 0.512948996022}
              2: {unobserved: 0.000247020788707, detected: 0.254402928474, displaced: 0.00600084104491, unrecognised: 0.121187132259, missing: 0.618162077433}
              4: {unobserved: 0.00125749755818, detected: 0.315912880958, displaced: 0.000662309673419, unrecognised: 0.0935102962685, missing: 0.588657015542}
              8: {unobserved: 0.000413257293991, detected: 0.260703871433, displaced: 0.00232500618704, unrecognised: 0.000603931727577, missing: 0.735953933359}
              16: {unobserved: 0.000686846882206, detected: 0.00503735862149, displaced: 0.000354387038697, unrecognised: 0.00151880159442, missing: 0.992402605863}
              32: {unobserved: 0.00273277376537, detected: 0.0218095249892, displaced: 0.00153433844145, unrecognised: 0.00657573617765, missing: 0.967347626626}
          failure:
            unobserved:
              1: {unobserved: 0.998819102448, detected: 8.06186296226e-06, displaced: 8.06186296226e-06, unrecognised: 2.41855888868e-05, missing: 0.00114058823761}
              2: {unobserved: 0.999913626712, detected: 1.23390411221e-05, displaced: 1.23390411221e-05, unrecognised: 3.70171233664e-05, missing: 2.46780822443e-05}
              4: {unobserved: 0.964961374662, detected: 0.00500551790541, displaced: 0.00500551790541, unrecognised: 0.0150165537162, missing: 0.0100110358108}
              8: {unobserved: 0.978108913396, detected: 0.000149448137931, displaced: 0.000149448137931, unrecognised: 0.0212932940523, missing: 0.000298896275862}
              16: {unobserved: 0.964833257917, detected: 0.000240079636815, displaced: 0.000240079636815, unrecognised: 0.0342064235356, missing: 0.000480159273629}
              32: {unobserved: 0.999998154164, detected: 2.63690808252e-07, displaced: 2.63690808252e-07, unrecognised: 7.91072424756e-07, missing: 5.27381616504e-07}
            detected:
              1: {unobserved: 0.00581849546811, detected: 0.29393729479, displaced: 0.000473208886888, unrecognised: 0.685192438337, missing: 0.0145785625178}
              2: {unobserved: 0.000210682211755, detected: 0.305594000417, displaced: 0.000604028956443, unrecognised: 0.692383230502, missing: 0.00120805791289}
              4: {unobserved: 0.030942847042, detected: 0.227683636808, displaced: 0.00120442425167, unrecognised: 0.737760243395, missing: 0.00240884850335}
              8: {unobserved: 0.0142285873638, detected: 0.282321699298, displaced: 0.00214818049818, unrecognised: 0.697005171843, missing: 0.00429636099635}
              16: {unobserved: 0.0200791355168, detected: 0.310538302125, displaced: 0.00690085115833, unrecognised: 0.648680008883, missing: 0.0138017023167}
              32: {unobserved: 0.0474455139952, detected: 0.301865858241, displaced: 0.00670813018313, unrecognised: 0.630564237214, missing: 0.0134162603663}
            displaced:
              1: {unobserved: 0.0631012559648, detected: 0.124248220535, displaced: 0.00111935333815, unrecognised: 0.808173110147, missing: 0.00335806001446}
              2: {unobserved: 0.0142156156675, detected: 0.130731262438, displaced: 0.00117775912107, unrecognised: 0.85034208541, missing: 0.0035332773632}
              4: {unobserved: 0.00399962054097, detected: 0.132086071828, displaced: 0.00118996461106, unrecognised: 0.859154449187, missing: 0.00356989383319}
              8: {unobserved: 0.00409212912302, detected: 0.132073803665, displaced: 0.00118985408707, unrecognised: 0.859074650864, missing: 0.00356956226121}
              16: {unobserved: 0.000162074793097, detected: 0.132594993665, displaced: 0.00119454949248, unrecognised: 0.862464733572, missing: 0.00358364847744}
              32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
            unrecognised:
              1: {unobserved: 0.0506515639319, detected: 0.138935074442, displaced: 3.78803477748e-05, unrecognised: 0.810337600931, missing: 3.78803477748e-05}
              2: {unobserved: 0.0239311406642, detected: 0.110822417653, displaced: 3.55998031463e-05, unrecognised: 0.865175242076, missing: 3.55998031463e-05}
              4: {unobserved: 0.00468244436834, detected: 0.0833673459223, displaced: 6.36324429419e-05, unrecognised: 0.911822944824, missing: 6.36324429419e-05}
              8: {unobserved: 0.00180906235543, detected: 0.0352897184236, displaced: 5.7220837531e-05, unrecognised: 0.962786777546, missing: 5.7220837531e-05}
              16: {unobserved: 0.000803302189925, detected: 0.00355126652081, displaced: 5.72784922711e-05, unrecognised: 0.995530874305, missing: 5.72784922711e-05}
              32: {unobserved: 0.00662724306688, detected: 0.00755431919616, displaced: 0.000121843858003, unrecognised: 0.985574750021, missing: 0.000121843858003}
            missing:
              1: {unobserved: 0.00123190828164, detected: 0.166101154048, displaced: 0.166101154048, unrecognised: 0.500464629575, missing: 0.166101154048}
              2: {unobserved: 0.000247020788707, detected: 0.199950595842, displaced: 0.199950595842, unrecognised: 0.399901191685, missing: 0.199950595842}
              4: {unobserved: 0.00125749755818, detected: 0.199748500488, displaced: 0.199748500488, unrecognised: 0.399497000977, missing: 0.199748500488}
              8: {unobserved: 0.000413257293991, detected: 0.199917348541, displaced: 0.199917348541, unrecognised: 0.399834697082, missing: 0.199917348541}
              16: {unobserved: 0.000686846882206, detected: 0.199862630624, displaced: 0.199862630624, unrecognised: 0.399725261247, missing: 0.199862630624}
              32: {unobserved: 0.00273277376537, detected: 0.199453445247, displaced: 0.199453445247, unrecognised: 0.398906890494, missing: 0.199453445247}
        detection:
          success: {effect: 0.0707096774194, pose: 0.0526451612903, held: 0.180129032258, grip: 0.213677419355, still: 0.233806451613, seen: 0.249032258065}
          failure: {effect: 0.295983086681, pose: 0.0126849894292, held: 0.0126849894292, grip: 0.0126849894292, still: 0.0380549682875, seen: 0.627906976744}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        unobserved:
          1: {unobserved: 0.974492612868, detected: 0.0236421688754, displaced: 4.41507827702e-06, unrecognised: 1.56534593458e-05, missing: 0.00184514971936}
          2: {unobserved: 0.996380959239, detected: 0.00270099523392, displaced: 0.000895722210146, unrecognised: 7.70450765412e-06, missing: 1.4618809395e-05}
          4: {unobserved: 0.986398385367, detected: 0.00182082706305, displaced: 1.10077312803e-06, unrecognised: 0.0117722815956, missing: 7.40520104311e-06}
          8: {unobserved: 0.983316152439, detected: 0.0130299745432, displaced: 0.00130303776645, unrecognised: 2.24596126385e-06, missing: 0.00234858928988}
          16: {unobserved: 0.982701832306, detected: 0.00537539325733, displaced: 0.000503992986987, unrecognised: 0.00201578638846, missing: 0.0094029950612}
          32: {unobserved: 0.999147777677, detected: 2.41071585828e-06, displaced: 0.000106121128385, unrecognised: 9.1279532498e-07, missing: 0.000742777683667}
        detected:
          1: {unobserved: 0.0170298809603, detected: 0.851410136497, displaced: 0.0114455122536, unrecognised: 0.0486321646049, missing: 0.0714823056845}
          2: {unobserved: 0.00941749486547, detected: 0.937307198024, displaced: 0.0059877395984, unrecognised: 0.0149785830494, missing: 0.0323089844631}
          4: {unobserved: 0.00706226725085, detected: 0.969525684802, displaced: 0.00708799169342, unrecognised: 0.00993472790981, missing: 0.00638932834401}
          8: {unobserved: 0.0315725838747, detected: 0.953402572236, displaced: 0.00286047734525, unrecognised: 0.0102497021478, missing: 0.00191466439659}
          16: {unobserved: 0.00672651892786, detected: 0.985987274384, displaced: 0.000375478441041, unrecognised: 0.00690278375211, missing: 7.94449505016e-06}
          32: {unobserved: 0.0109680356428, detected: 0.984620411079, displaced: 4.87097230393e-06, unrecognised: 0.00439335122393, missing: 1.3331082095e-05}
        displaced:
          1: {unobserved: 0.0262025119295, detected: 0.151598207593, displaced: 0.785994158504, unrecognised: 7.423871983e-05, missing: 0.0361308832537}
          2: {unobserved: 0.0213234235013, detected: 0.03656872706, displaced: 0.927186841486, unrecognised: 5.99014549006e-05, missing: 0.0148611064981}
          4: {unobserved: 0.00559946875736, detected: 0.0058802563939, displaced: 0.967006444416, unrecognised: 4.41141789592e-05, missing: 0.021469716254}
          8: {unobserved: 0.00736583242143, detected: 0.0147570584089, displaced: 0.959641092612, unrecognised: 3.00437790156e-05, missing: 0.018205972779}
          16: {unobserved: 0.000291734627574, detected: 0.000378509742737, displaced: 0.986144499592, unrecognised: 0.00325237984281, missing: 0.0099328761947}
          32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
        unrecognised:
          1: {unobserved: 0.0839434681428, detected: 0.529782298989, displaced: 0.00364455762843, unrecognised: 0.230002855596, missing: 0.152626819644}
          2: {unobserved: 0.0345251785093, detected: 0.320736184444, displaced: 0.0205370922532, unrecognised: 0.579342345168, missing: 0.0448591996249}
          4: {unobserved: 0.0299676439574, detected: 0.167181846325, displaced: 0.000580159641229, unrecognised: 0.795308434382, missing: 0.00696191569475}
          8: {unobserved: 0.0121207177814, detected: 0.0938683087111, displaced: 0.00051676120695, unrecognised: 0.887293077817, missing: 0.0062011344834}
          16: {unobserved: 0.00257056700776, detected: 0.0468343806341, displaced: 0.000965657332661, unrecognised: 0.938041507034, missing: 0.0115878879919}
          32: {unobserved: 0.00662724306688, detected: 0.377871205578, displaced: 0.00779115887791, unrecognised: 0.514216485942, missing: 0.0934939065349}
        missing:
          1: {unobserved: 0.0280875088215, detected: 0.366634647701, displaced: 0.0221532836058, unrecognised: 0.0918067928114, missing: 0.49131776706}
          2: {unobserved: 0.00449577835447, detected: 0.206944831403, displaced: 0.0124552754082, unrecognised: 0.0905395039522, missing: 0.685564610882}
          4: {unobserved: 0.0116947272911, detected: 0.163368111688, displaced: 0.011663571634, unrecognised: 0.0467584316178, missing: 0.76651515777}
          8: {unobserved: 0.000867840317382, detected: 0.034370949135, displaced: 0.00744107714384, unrecognised: 0.00193285617886, missing: 0.955387277225}
          16: {unobserved: 0.000686846882206, detected: 0.00503735862149, displaced: 0.000354387038697, unrecognised: 0.00151880159442, missing: 0.992402605863}
          32: {unobserved: 0.00273277376537, detected: 0.0218095249892, displaced: 0.00153433844145, unrecognised: 0.00657573617765, missing: 0.967347626626}
      failure:
        unobserved:
          1: {unobserved: 0.974492612868, detected: 0.000174136239985, displaced: 0.000174136239985, unrecognised: 0.000522408719954, missing: 0.0246367059324}
          2: {unobserved: 0.996380959239, detected: 0.000517005823017, displaced: 0.000517005823017, unrecognised: 0.00155101746905, missing: 0.00103401164603}
          4: {unobserved: 0.986398385367, detected: 0.00194308780468, displaced: 0.00194308780468, unrecognised: 0.00582926341405, missing: 0.00388617560937}
          8: {unobserved: 0.983316152439, detected: 0.000113898866538, displaced: 0.000113898866538, unrecognised: 0.0162282520947, missing: 0.000227797733076}
          16: {unobserved: 0.982701832306, detected: 0.000118092765254, displaced: 0.000118092765254, unrecognised: 0.016825796633, missing: 0.000236185530507}
          32: {unobserved: 0.999147777677, detected: 0.000121746046176, displaced: 0.000121746046176, unrecognised: 0.000365238138529, missing: 0.000243492092353}
        detected:
          1: {unobserved: 0.0170298809603, detected: 0.29062256372, displaced: 0.000467872509953, unrecognised: 0.677465522751, missing: 0.0144141600585}
          2: {unobserved: 0.00941749486547, detected: 0.425043219699, displaced: 0.000840129099681, unrecognised: 0.563018898137, missing: 0.00168025819936}
          4: {unobserved: 0.00706226725085, detected: 0.233294469192, displaced: 0.00123410500823, unrecognised: 0.755940948532, missing: 0.00246821001645}
          8: {unobserved: 0.0315725838747, detected: 0.277354435585, displaced: 0.00211038468204, unrecognised: 0.684741826494, missing: 0.00422076936408}
          16: {unobserved: 0.00672651892786, detected: 0.314769765128, displaced: 0.00699488366952, unrecognised: 0.657519064935, missing: 0.013989767339}
          32: {unobserved: 0.0109680356428, detected: 0.313425622508, displaced: 0.0069650138335, unrecognised: 0.654711300349, missing: 0.013930027667}
        displaced:
          1: {unobserved: 0.0262025119295, detected: 0.129141602361, displaced: 0.0011634378591, unrecognised: 0.840002134273, missing: 0.00349031357731}
          2: {unobserved: 0.0213234235013, detected: 0.12978864993, displaced: 0.00116926711649, unrecognised: 0.844210858103, missing: 0.00350780134946}
          4: {unobserved: 0.00559946875736, detected: 0.131873905577, displaced: 0.0011880532034, unrecognised: 0.857774412852, missing: 0.00356415961019}
          8: {unobserved: 0.00736583242143, detected: 0.131639656632, displaced: 0.00118594285254, unrecognised: 0.856250739536, missing: 0.00355782855763}
          16: {unobserved: 0.000291734627574, detected: 0.132577798634, displaced: 0.00119439458228, unrecognised: 0.86235288841, missing: 0.00358318374685}
          32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
        unrecognised:
          1: {unobserved: 0.0839434681428, detected: 0.192602004993, displaced: 5.25125204025e-05, unrecognised: 0.723349501824, missing: 5.25125204025e-05}
          2: {unobserved: 0.0345251785093, detected: 0.155035394803, displaced: 4.98024646329e-05, unrecognised: 0.810339821758, missing: 4.98024646329e-05}
          4: {unobserved: 0.0299676439574, detected: 0.081249469101, displaced: 6.20159146178e-05, unrecognised: 0.888658855112, missing: 6.20159146178e-05}
          8: {unobserved: 0.0121207177814, detected: 0.0349251635045, displaced: 5.66297266147e-05, unrecognised: 0.952840859261, missing: 5.66297266147e-05}
          16: {unobserved: 0.00257056700776, detected: 0.00354498544682, displaced: 5.71771846262e-05, unrecognised: 0.993770093176, missing: 5.71771846262e-05}
          32: {unobserved: 0.00662724306688, detected: 0.00755431919616, displaced: 0.000121843858003, unrecognised: 0.985574750021, missing: 0.000121843858003}
        missing:
          1: {unobserved: 0.0280875088215, detected: 0.161634905797, displaced: 0.161634905797, unrecognised: 0.487007773787, missing: 0.161634905797}
          2: {unobserved: 0.00449577835447, detected: 0.199100844329, displaced: 0.199100844329, unrecognised: 0.398201688658, missing: 0.199100844329}
          4: {unobserved: 0.0116947272911, detected: 0.197661054542, displaced: 0.197661054542, unrecognised: 0.395322109084, missing: 0.197661054542}
          8: {unobserved: 0.000867840317382, detected: 0.199826431937, displaced: 0.199826431937, unrecognised: 0.399652863873, missing: 0.199826431937}
          16: {unobserved: 0.000686846882206, detected: 0.199862630624, displaced: 0.199862630624, unrecognised: 0.399725261247, missing: 0.199862630624}
          32: {unobserved: 0.00273277376537, detected: 0.199453445247, displaced: 0.199453445247, unrecognised: 0.398906890494, missing: 0.199453445247}
  gripper:
    prior: 0.0826446280992
    onset: 0.0804953560372
    recovery: 0.0217391304348
    tick_onset: 0.122807017544
    evidence_weight: 1
    cpt:
      success: {idle: 0.484620853813, holding: 0.510544569257, weak: 3.31135406185e-05, empty: 0.00307955927752, closed_empty: 0.00168879057155, off_command: 3.31135406185e-05}
      failure: {idle: 0.484620853813, holding: 0.00186057453497, weak: 0.246991269517, empty: 0.209314635184, closed_empty: 0.0386069216006, off_command: 0.0186057453497}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.134328358209, pose: 0.373134328358, held: 0.208955223881, grip: 0.0149253731343, still: 0.149253731343, seen: 0.119402985075}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
    by_action:  # the emissions within these actions
      move-to-loc:
        onset: 0.190677674579
        evidence_weight: 1
        cpt:
          success: {idle: 0.00178388044348, holding: 0.99789493688, weak: 6.20141018707e-08, empty: 0.000317895928712, closed_empty: 3.1627191954e-06, off_command: 6.20141018707e-08}
          failure: {idle: 0.00178388044348, holding: 0.0357905928484, weak: 0.2933121509, empty: 0.663004448347, closed_empty: 0.00412228438436, off_command: 0.0019866430768}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.932252056864, holding: 0.0595389005318, weak: 8.97755955138e-07, empty: 8.97755955138e-07, closed_empty: 0.00820634933586, off_command: 8.97755955138e-07}
              2: {idle: 0.996440431919, holding: 0.00184526133368, weak: 7.44060151698e-07, empty: 7.44060151698e-07, closed_empty: 0.00171207456652, off_command: 7.44060151698e-07}
              4: {idle: 0.998754823052, holding: 5.20561218604e-05, weak: 2.60280609302e-07, empty: 2.60280609302e-07, closed_empty: 0.0011923399844, off_command: 2.60280609302e-07}
              8: {idle: 0.999358126202, holding: 0.000573101605272, weak: 2.86550802636e-06, empty: 2.86550802636e-06, closed_empty: 6.01756685536e-05, off_command: 2.86550802636e-06}
              16: {idle: 0.997887209072, holding: 0.00210842864205, weak: 1.81761915609e-07, empty: 1.81761915609e-07, closed_empty: 3.8170002278e-06, off_command: 1.81761915609e-07}
              32: {idle: 0.929321258961, holding: 0.0654863258453, weak: 1.75041773818e-07, empty: 1.75041773818e-07, closed_empty: 0.00519189006857, off_command: 1.75041773818e-07}
            holding:
              1: {idle: 0.000813386312452, holding: 0.999186166782, weak: 5.58632283894e-08, empty: 2.79316141947e-07, closed_empty: 5.58632283894e-08, off_command: 5.58632283894e-08}
              2: {idle: 0.000591653631174, holding: 0.999408221059, weak: 1.56636740262e-08, empty: 7.8318370131e-08, closed_empty: 1.56636740262e-08, off_command: 1.56636740262e-08}
              4: {idle: 0.000163619206139, holding: 0.996480131181, weak: 4.75690050775e-09, empty: 0.003356235342, closed_empty: 4.75690050775e-09, off_command: 4.75690050775e-09}
              8: {idle: 6.85350853896e-05, holding: 0.999927084665, weak: 1.731810798e-09, empty: 4.37505396503e-06, closed_empty: 1.731810798e-09, off_command: 1.731810798e-09}
              16: {idle: 0.000165476441679, holding: 0.999834518664, weak: 6.11792967789e-10, empty: 3.05896483895e-09, closed_empty: 6.11792967789e-10, off_command: 6.11792967789e-10}
              32: {idle: 0.000146568050969, holding: 0.999851231968, weak: 4.35590076931e-10, empty: 2.19867458547e-06, closed_empty: 4.35590076931e-10, off_command: 4.35590076931e-10}
            weak:
              1: {idle: 0.000732433051041, holding: 0.989893815678, weak: 6.42037758256e-05, empty: 0.00597095115178, closed_empty: 0.0032743925671, off_command: 6.42037758256e-05}
              2: {idle: 0.000549324788281, holding: 0.990075206272, weak: 6.42155406844e-05, empty: 0.00597204528365, closed_empty: 0.0032749925749, off_command: 6.42155406844e-05}
              4: {idle: 0.000639624753478, holding: 0.989985753376, weak: 6.42097388362e-05, empty: 0.00597150571177, closed_empty: 0.00327469668065, off_command: 6.42097388362e-05}
              8: {idle: 0.000385889314082, holding: 0.99023710862, weak: 6.42260415501e-05, empty: 0.00597302186416, closed_empty: 0.00327552811906, off_command: 6.42260415501e-05}
              16: {idle: 0.000240683541257, holding: 0.990380952272, weak: 6.42353711423e-05, empty: 0.00597388951623, closed_empty: 0.00327600392826, off_command: 6.42353711423e-05}
              32: {idle: 0.00057645193832, holding: 0.990048333591, weak: 6.42137977423e-05, empty: 0.00597188319004, closed_empty: 0.00327490368486, off_command: 6.42137977423e-05}
            empty:
              1: {idle: 0.00031746031746, holding: 0.349544948611, weak: 0.00320044981876, empty: 0.640536241615, closed_empty: 0.00320044981876, off_command: 0.00320044981876}
              2: {idle: 0.000270562770563, holding: 0.0152733568325, weak: 0.00305467136651, empty: 0.975292066297, closed_empty: 0.00305467136651, off_command: 0.00305467136651}
              4: {idle: 0.000512032770097, holding: 0.00883630304585, weak: 0.00176726060917, empty: 0.985349882357, closed_empty: 0.00176726060917, off_command: 0.00176726060917}
              8: {idle: 0.000369139904024, holding: 0.011196122564, weak: 0.0022392245128, empty: 0.981717063994, closed_empty: 0.0022392245128, off_command: 0.0022392245128}
              16: {idle: 0.000471475719, holding: 0.056153287881, weak: 0.0112306575762, empty: 0.909683263671, closed_empty: 0.0112306575762, off_command: 0.0112306575762}
              32: {idle: 0.000587889476778, holding: 0.0561467477822, weak: 0.0112293495564, empty: 0.909577314072, closed_empty: 0.0112293495564, off_command: 0.0112293495564}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00626493502102, weak: 0.00626493502102, empty: 0.00626493502102, closed_empty: 0.862081162789, off_command: 0.00626493502102}
              2: {idle: 0.14658210007, holding: 0.00732416577805, weak: 0.00732416577805, empty: 0.00732416577805, closed_empty: 0.824121236817, off_command: 0.00732416577805}
              4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
              8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
              16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
              32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
            off_command:
              1: {idle: 0.211764705882, holding: 0.780841156817, weak: 5.06447760291e-05, empty: 0.00470996417071, closed_empty: 0.00258288357749, off_command: 5.06447760291e-05}
              2: {idle: 0.0840336134454, holding: 0.907374052165, weak: 5.8851605407e-05, empty: 0.00547319930285, closed_empty: 0.00300143187576, off_command: 5.8851605407e-05}
              4: {idle: 0.0735294117647, holding: 0.917779717901, weak: 5.95265091387e-05, empty: 0.0055359653499, closed_empty: 0.00303585196608, off_command: 5.95265091387e-05}
              8: {idle: 0.0588235294118, holding: 0.932347649931, weak: 6.04713743632e-05, empty: 0.00562383781577, closed_empty: 0.00308404009252, off_command: 6.04713743632e-05}
              16: {idle: 0.0420168067227, holding: 0.948996715109, weak: 6.15512203339e-05, empty: 0.00572426349106, closed_empty: 0.00313911223703, off_command: 6.15512203339e-05}
              32: {idle: 0.12091503268, holding: 0.870838603582, weak: 5.64819434156e-05, empty: 0.00525282073765, closed_empty: 0.0028805791142, off_command: 5.64819434156e-05}
          failure:
            idle:
              1: {idle: 0.932252056864, holding: 0.00233613597019, weak: 0.0163529517913, empty: 0.0373781755231, closed_empty: 0.00233613597019, off_command: 0.00934454388077}
              2: {idle: 0.996440431919, holding: 1.09803157206e-05, weak: 7.68622100444e-05, empty: 0.00017568505153, closed_empty: 1.09803157206e-05, off_command: 0.00328506018764}
              4: {idle: 0.998754823052, holding: 4.29371361411e-05, weak: 0.000300559952987, empty: 0.000686994178257, closed_empty: 4.29371361411e-05, off_command: 0.000171748544564}
              8: {idle: 0.999358126202, holding: 1.03635944736e-06, weak: 7.25451613153e-06, empty: 1.65817511578e-05, closed_empty: 1.03635944736e-06, off_command: 0.000615964811721}
              16: {idle: 0.997887209072, holding: 8.83858485471e-07, weak: 6.1870093983e-06, empty: 0.00210130076771, closed_empty: 8.83858485471e-07, off_command: 3.53543394188e-06}
              32: {idle: 0.929321258961, holding: 1.82807008252e-05, weak: 0.032504242159, empty: 0.0380648146753, closed_empty: 1.82807008252e-05, off_command: 7.31228033008e-05}
            holding:
              1: {idle: 0.000813386312452, holding: 0.0950258376033, weak: 0.253402233609, empty: 0.587407984073, closed_empty: 0.0316752792011, off_command: 0.0316752792011}
              2: {idle: 0.000591653631174, holding: 0.152819239849, weak: 0.449291840962, empty: 0.378965508386, closed_empty: 0.00916587858595, off_command: 0.00916587858595}
              4: {idle: 0.000163619206139, holding: 0.0328405715255, weak: 0.228429104814, empty: 0.716672990104, closed_empty: 0.0109468571752, off_command: 0.0109468571752}
              8: {idle: 6.85350853896e-05, holding: 0.125004880266, weak: 0.214631010454, empty: 0.647573051224, closed_empty: 0.00636126148564, off_command: 0.00636126148564}
              16: {idle: 0.000165476441679, holding: 0.11109272484, weak: 0.29624726624, empty: 0.518432715919, closed_empty: 0.0370309082799, off_command: 0.0370309082799}
              32: {idle: 0.000146568050969, holding: 0.111094825772, weak: 0.296252868726, empty: 0.51844252027, closed_empty: 0.0370316085907, off_command: 0.0370316085907}
            weak:
              1: {idle: 0.000732433051041, holding: 0.000164771063009, weak: 0.969829543086, empty: 0.0289437106737, closed_empty: 0.000164771063009, off_command: 0.000164771063009}
              2: {idle: 0.000549324788281, holding: 0.00011901738145, weak: 0.988283265012, empty: 0.0108103580553, closed_empty: 0.00011901738145, off_command: 0.00011901738145}
              4: {idle: 0.000639624753478, holding: 0.000175893104093, weak: 0.982856311548, empty: 0.0159763843864, closed_empty: 0.000175893104093, off_command: 0.000175893104093}
              8: {idle: 0.000385889314082, holding: 0.000102487959458, weak: 0.989997657443, empty: 0.00930898936446, closed_empty: 0.000102487959458, off_command: 0.000102487959458}
              16: {idle: 0.000240683541257, holding: 6.26962663502e-05, weak: 0.999195050062, empty: 0.000376177598101, closed_empty: 6.26962663502e-05, off_command: 6.26962663502e-05}
              32: {idle: 0.00057645193832, holding: 0.000157135263284, weak: 0.998009330692, empty: 0.000942811579701, closed_empty: 0.000157135263284, off_command: 0.000157135263284}
            empty:
              1: {idle: 0.00031746031746, holding: 8.92938255426e-05, weak: 0.012877521502, empty: 0.986358549053, closed_empty: 0.000267881476628, off_command: 8.92938255426e-05}
              2: {idle: 0.000270562770563, holding: 7.30620142412e-05, weak: 0.0155857868149, empty: 0.9787292021, closed_empty: 0.00526832428586, off_command: 7.30620142412e-05}
              4: {idle: 0.000512032770097, holding: 0.000263073623661, weak: 0.00157844174197, empty: 0.978413778581, closed_empty: 0.0189695996599, off_command: 0.000263073623661}
              8: {idle: 0.000369139904024, holding: 0.000146144777463, weak: 0.000876868664777, empty: 0.998023267544, closed_empty: 0.000438434332389, off_command: 0.000146144777463}
              16: {idle: 0.000471475719, holding: 0.000152284192907, weak: 0.000913705157444, empty: 0.997853398159, closed_empty: 0.000456852578722, off_command: 0.000152284192907}
              32: {idle: 0.000587889476778, holding: 0.000192883739364, weak: 0.00115730243618, empty: 0.99729038939, closed_empty: 0.000578651218092, off_command: 0.000192883739364}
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
          success: {idle: 0.591061600744, holding: 0.386677182652, weak: 5.024350869e-08, empty: 0.0222585536979, closed_empty: 2.56241894319e-06, off_command: 5.024350869e-08}
          failure: {idle: 0.591061600744, holding: 4.88204464395e-06, weak: 0.214062258347, empty: 0.158860558763, closed_empty: 0.0359618796548, off_command: 4.88204464395e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.993281195722, holding: 0.00590468435027, weak: 8.90336484434e-08, empty: 8.90336484434e-08, closed_empty: 0.000813852826697, off_command: 8.90336484434e-08}
              2: {idle: 0.999814283404, holding: 9.62745043659e-05, weak: 3.88205296538e-08, empty: 3.88205296538e-08, closed_empty: 8.93256295578e-05, off_command: 3.88205296538e-08}
              4: {idle: 0.999966647046, holding: 1.39436040697e-06, weak: 6.97180203487e-09, empty: 6.97180203487e-09, closed_empty: 3.19376781536e-05, off_command: 6.97180203487e-09}
              8: {idle: 0.999990753319, holding: 8.25596550226e-06, weak: 4.12798275113e-08, empty: 4.12798275113e-08, closed_empty: 8.66876377737e-07, off_command: 4.12798275113e-08}
              16: {idle: 0.99997808687, holding: 2.18678856565e-05, weak: 1.88517112127e-09, empty: 1.88517112127e-09, closed_empty: 3.95885935467e-08, off_command: 1.88517112127e-09}
              32: {idle: 0.999010332681, holding: 0.000916961388732, weak: 2.45099333234e-09, empty: 2.45099333234e-09, closed_empty: 7.26985773896e-05, off_command: 2.45099333234e-09}
            holding:
              1: {idle: 0.00189159607547, holding: 0.998107269011, weak: 1.41864245393e-07, empty: 7.09321226966e-07, closed_empty: 1.41864245393e-07, off_command: 1.41864245393e-07}
              2: {idle: 0.00147913407794, holding: 0.998520547248, weak: 3.98343065459e-08, empty: 1.99171532729e-07, closed_empty: 3.98343065459e-08, off_command: 3.98343065459e-08}
              4: {idle: 0.000372955543405, holding: 0.999599374578, weak: 1.09397868503e-08, empty: 2.76370593666e-05, closed_empty: 1.09397868503e-08, off_command: 1.09397868503e-08}
              8: {idle: 0.000121254381843, holding: 0.999871037269, weak: 3.04763525886e-09, empty: 7.69920636747e-06, closed_empty: 3.04763525886e-09, off_command: 3.04763525886e-09}
              16: {idle: 0.000256853994814, holding: 0.999743138376, weak: 9.53707707347e-10, empty: 4.76853853673e-09, closed_empty: 9.53707707347e-10, off_command: 9.53707707347e-10}
              32: {idle: 0.000360884283772, holding: 0.999633664338, weak: 1.0793574737e-09, empty: 5.44814028545e-06, closed_empty: 1.0793574737e-09, off_command: 1.0793574737e-09}
            weak:
              1: {idle: 0.000401656834442, holding: 0.990221489008, weak: 6.42250284738e-05, empty: 0.00597292764806, closed_empty: 0.00327547645216, off_command: 6.42250284738e-05}
              2: {idle: 0.0002030113348, holding: 0.99041827109, weak: 6.4237791613e-05, empty: 0.00597411462001, closed_empty: 0.00327612737226, off_command: 6.4237791613e-05}
              4: {idle: 0.000105143795092, holding: 0.990515220571, weak: 6.42440796842e-05, empty: 0.00597469941063, closed_empty: 0.00327644806389, off_command: 6.42440796842e-05}
              8: {idle: 3.82700146197e-05, holding: 0.990581467034, weak: 6.42483763805e-05, empty: 0.00597509900338, closed_empty: 0.0032766671954, off_command: 6.42483763805e-05}
              16: {idle: 1.48876417272e-05, holding: 0.990604630066, weak: 6.42498787174e-05, empty: 0.00597523872072, closed_empty: 0.00327674381459, off_command: 6.42498787174e-05}
              32: {idle: 8.54002871585e-05, holding: 0.990534778873, weak: 6.42453482211e-05, empty: 0.00597481738456, closed_empty: 0.00327651275927, off_command: 6.42453482211e-05}
            empty:
              1: {idle: 0.0002035002035, holding: 0.103308555832, weak: 0.00159995357029, empty: 0.891688083254, closed_empty: 0.00159995357029, off_command: 0.00159995357029}
              2: {idle: 0.000110059432093, holding: 0.00416448990061, weak: 0.000832897980122, empty: 0.993226756727, closed_empty: 0.000832897980122, off_command: 0.000832897980122}
              4: {idle: 6.60687445287e-05, holding: 0.00139522636485, weak: 0.000279045272969, empty: 0.997701569072, closed_empty: 0.000279045272969, off_command: 0.000279045272969}
              8: {idle: 3.43385957231e-05, holding: 0.00223931294493, weak: 0.000447862588986, empty: 0.996382760692, closed_empty: 0.000447862588986, off_command: 0.000447862588986}
              16: {idle: 5.6016917109e-05, holding: 0.0561766282631, weak: 0.0112353256526, empty: 0.910061377862, closed_empty: 0.0112353256526, off_command: 0.0112353256526}
              32: {idle: 8.70947373005e-05, holding: 0.0561748823181, weak: 0.0112349764636, empty: 0.910033093554, closed_empty: 0.0112349764636, off_command: 0.0112349764636}
            closed_empty:
              1: {idle: 0.0967363689662, holding: 0.00637879274527, weak: 0.00637879274527, empty: 0.00637879274527, closed_empty: 0.877748460053, off_command: 0.00637879274527}
              2: {idle: 0.109936575053, holding: 0.00763866340023, weak: 0.00763866340023, empty: 0.00763866340023, closed_empty: 0.859508771346, off_command: 0.00763866340023}
              4: {idle: 0.0251162790698, holding: 0.027853820598, weak: 0.027853820598, empty: 0.027853820598, closed_empty: 0.863468438538, off_command: 0.027853820598}
              8: {idle: 0.0128144280968, holding: 0.0282053020544, weak: 0.0282053020544, empty: 0.0282053020544, closed_empty: 0.874364363686, off_command: 0.0282053020544}
              16: {idle: 0.00660520159626, holding: 0.0283827085258, weak: 0.0283827085258, empty: 0.0283827085258, closed_empty: 0.8798639643, off_command: 0.0283827085258}
              32: {idle: 0.00820123398196, holding: 0.0283371076005, weak: 0.0283371076005, empty: 0.0283371076005, closed_empty: 0.878450335616, off_command: 0.0283371076005}
            off_command:
              1: {idle: 0.211764705882, holding: 0.780841156817, weak: 5.06447760291e-05, empty: 0.00470996417071, closed_empty: 0.00258288357749, off_command: 5.06447760291e-05}
              2: {idle: 0.0840336134454, holding: 0.907374052165, weak: 5.8851605407e-05, empty: 0.00547319930285, closed_empty: 0.00300143187576, off_command: 5.8851605407e-05}
              4: {idle: 0.0735294117647, holding: 0.917779717901, weak: 5.95265091387e-05, empty: 0.0055359653499, closed_empty: 0.00303585196608, off_command: 5.95265091387e-05}
              8: {idle: 0.0588235294118, holding: 0.932347649931, weak: 6.04713743632e-05, empty: 0.00562383781577, closed_empty: 0.00308404009252, off_command: 6.04713743632e-05}
              16: {idle: 0.0420168067227, holding: 0.948996715109, weak: 6.15512203339e-05, empty: 0.00572426349106, closed_empty: 0.00313911223703, off_command: 6.15512203339e-05}
              32: {idle: 0.12091503268, holding: 0.870838603582, weak: 5.64819434156e-05, empty: 0.00525282073765, closed_empty: 0.0028805791142, off_command: 5.64819434156e-05}
          failure:
            idle:
              1: {idle: 0.993281195722, holding: 0.000231682906135, weak: 0.00162178034294, empty: 0.00370692649816, closed_empty: 0.000231682906135, off_command: 0.000926731624539}
              2: {idle: 0.999814283404, holding: 5.72886037598e-07, weak: 4.01020226319e-06, empty: 9.16617660157e-06, closed_empty: 5.72886037598e-07, off_command: 0.000171394444573}
              4: {idle: 0.999966647046, holding: 1.15010186092e-06, weak: 8.05071302643e-06, empty: 1.84016297747e-05, closed_empty: 1.15010186092e-06, off_command: 4.60040744368e-06}
              8: {idle: 0.999990753319, holding: 1.49295478612e-08, weak: 1.04506835028e-07, empty: 2.38872765779e-07, closed_empty: 1.49295478612e-08, off_command: 8.87344266588e-06}
              16: {idle: 0.99997808687, holding: 9.16707158654e-09, weak: 6.41695011058e-08, empty: 2.17939578327e-05, closed_empty: 9.16707158654e-09, off_command: 3.66682863462e-08}
              32: {idle: 0.999010332681, holding: 2.55972473632e-07, weak: 0.0004551352461, empty: 0.00053299623816, closed_empty: 2.55972473632e-07, off_command: 1.02388989453e-06}
            holding:
              1: {idle: 0.00189159607547, holding: 0.0949232964119, weak: 0.253128790432, empty: 0.586774119473, closed_empty: 0.031641098804, off_command: 0.031641098804}
              2: {idle: 0.00147913407794, holding: 0.138820477138, weak: 0.398061653292, empty: 0.424839179249, closed_empty: 0.0183997781216, off_command: 0.0183997781216}
              4: {idle: 0.000372955543405, holding: 0.0603112516826, weak: 0.25219516035, empty: 0.646913131303, closed_empty: 0.0201037505609, off_command: 0.0201037505609}
              8: {idle: 0.000121254381843, holding: 0.104128340885, weak: 0.298583468244, empty: 0.569563827669, closed_empty: 0.0138015544101, off_command: 0.0138015544101}
              16: {idle: 0.000256853994814, holding: 0.111082571778, weak: 0.296220191409, empty: 0.518385334966, closed_empty: 0.0370275239261, off_command: 0.0370275239261}
              32: {idle: 0.000360884283772, holding: 0.111071012857, weak: 0.29618936762, empty: 0.518331393334, closed_empty: 0.0370236709525, off_command: 0.0370236709525}
            weak:
              1: {idle: 0.000401656834442, holding: 7.25002748129e-05, weak: 0.906657646149, empty: 0.0927231961926, closed_empty: 7.25002748129e-05, off_command: 7.25002748129e-05}
              2: {idle: 0.0002030113348, holding: 3.27310437426e-05, weak: 0.971727989521, empty: 0.027970806013, closed_empty: 3.27310437426e-05, off_command: 3.27310437426e-05}
              4: {idle: 0.000105143795092, holding: 1.57508672838e-05, weak: 0.983492292391, empty: 0.0163553112118, closed_empty: 1.57508672838e-05, off_command: 1.57508672838e-05}
              8: {idle: 3.82700146197e-05, holding: 5.34710090252e-06, weak: 0.990764516629, empty: 0.00918117205338, closed_empty: 5.34710090252e-06, off_command: 5.34710090252e-06}
              16: {idle: 1.48876417272e-05, holding: 2.00093025133e-06, weak: 0.999967103986, empty: 1.2005581508e-05, closed_empty: 2.00093025133e-06, off_command: 2.00093025133e-06}
              32: {idle: 8.54002871585e-05, holding: 1.25703272061e-05, weak: 0.999801466768, empty: 7.54219632367e-05, closed_empty: 1.25703272061e-05, off_command: 1.25703272061e-05}
            empty:
              1: {idle: 0.0002035002035, holding: 6.42949136932e-05, weak: 0.0892687177715, empty: 0.910206307457, closed_empty: 0.00019288474108, off_command: 6.42949136932e-05}
              2: {idle: 0.000110059432093, holding: 3.55460959731e-05, weak: 0.0886620615497, empty: 0.881567220214, closed_empty: 0.0295895666126, off_command: 3.55460959731e-05}
              4: {idle: 6.60687445287e-05, holding: 2.86986477125e-05, weak: 0.000172191886275, empty: 0.979453319809, closed_empty: 0.0202510222646, off_command: 2.86986477125e-05}
              8: {idle: 3.43385957231e-05, holding: 8.85715324758e-06, weak: 5.31429194855e-05, empty: 0.999868232719, closed_empty: 2.65714597427e-05, off_command: 8.85715324758e-06}
              16: {idle: 5.6016917109e-05, holding: 9.61769664801e-06, weak: 5.7706179888e-05, empty: 0.99983818842, closed_empty: 2.8853089944e-05, off_command: 9.61769664801e-06}
              32: {idle: 8.70947373005e-05, holding: 1.5430080911e-05, weak: 9.25804854661e-05, empty: 0.999743174373, closed_empty: 4.6290242733e-05, off_command: 1.5430080911e-05}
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
          success: {idle: 0.596476773985, holding: 0.3995233256, weak: 1.58848881781e-08, empty: 1.47729460056e-06, closed_empty: 0.0039983913507, off_command: 1.58848881781e-08}
          failure: {idle: 0.596476773985, holding: 4.28643326716e-05, weak: 0.0748049117853, empty: 0.177608916483, closed_empty: 0.000889434902936, off_command: 0.15017709851}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.872403866726, holding: 0.11213000014, weak: 2.05738818763e-08, empty: 2.05738818763e-08, closed_empty: 0.0154660714121, off_command: 2.05738818763e-08}
              2: {idle: 0.993208225855, holding: 0.00339720709732, weak: 1.50002819277e-08, empty: 1.50002819277e-08, closed_empty: 0.00339452204685, off_command: 1.50002819277e-08}
              4: {idle: 0.997667891061, holding: 3.62846218136e-07, weak: 1.81423109068e-09, empty: 1.81423109068e-09, closed_empty: 0.00233174065018, off_command: 1.81423109068e-09}
              8: {idle: 0.998799938741, holding: 0.00107148326655, weak: 5.35741633277e-06, empty: 5.35741633277e-06, closed_empty: 0.000112505742988, off_command: 5.35741633277e-06}
              16: {idle: 0.995986023577, holding: 0.00401395546354, weak: 8.7329155356e-10, empty: 8.7329155356e-10, closed_empty: 1.83391226248e-08, off_command: 8.7329155356e-10}
              32: {idle: 0.837714162506, holding: 0.150366531444, weak: 9.60640812786e-10, empty: 9.60640812786e-10, closed_empty: 0.011919303168, off_command: 9.60640812786e-10}
            holding:
              1: {idle: 0.014603500622, holding: 0.98539629433, weak: 2.56310519066e-08, empty: 1.28155259533e-07, closed_empty: 2.56310519066e-08, off_command: 2.56310519066e-08}
              2: {idle: 0.0204268411128, holding: 0.979573103418, weak: 6.93361180418e-09, empty: 3.46680590209e-08, closed_empty: 6.93361180418e-09, off_command: 6.93361180418e-09}
              4: {idle: 0.00941351395715, holding: 0.990581643679, weak: 1.91451614322e-09, empty: 4.83662040517e-06, closed_empty: 1.91451614322e-09, off_command: 1.91451614322e-09}
              8: {idle: 0.00360166509612, holding: 0.996396927251, weak: 5.56540941748e-10, empty: 1.40598306507e-06, closed_empty: 5.56540941748e-10, off_command: 5.56540941748e-10}
              16: {idle: 0.00381234206821, holding: 0.996187656166, weak: 2.20731246734e-10, empty: 1.10365623367e-09, closed_empty: 2.20731246734e-10, off_command: 2.20731246734e-10}
              32: {idle: 0.0167209718147, holding: 0.982779229285, weak: 9.89587665137e-08, empty: 0.000499502023729, closed_empty: 9.89587665137e-08, off_command: 9.89587665137e-08}
            weak:
              1: {idle: 0.000691742325984, holding: 0.989934124699, weak: 6.42063902386e-05, empty: 0.00597119429219, closed_empty: 0.00327452590217, off_command: 6.42063902386e-05}
              2: {idle: 0.000518806744488, holding: 0.990105438037, weak: 6.42175014942e-05, empty: 0.00597222763896, closed_empty: 0.0032750925762, off_command: 6.42175014942e-05}
              4: {idle: 0.000639624753478, holding: 0.989985753376, weak: 6.42097388362e-05, empty: 0.00597150571177, closed_empty: 0.00327469668065, off_command: 6.42097388362e-05}
              8: {idle: 0.000385889314082, holding: 0.99023710862, weak: 6.42260415501e-05, empty: 0.00597302186416, closed_empty: 0.00327552811906, off_command: 6.42260415501e-05}
              16: {idle: 0.000240683541257, holding: 0.990380952272, weak: 6.42353711423e-05, empty: 0.00597388951623, closed_empty: 0.00327600392826, off_command: 6.42353711423e-05}
              32: {idle: 0.00057645193832, holding: 0.990048333591, weak: 6.42137977423e-05, empty: 0.00597188319004, closed_empty: 0.00327490368486, off_command: 6.42137977423e-05}
            empty:
              1: {idle: 0.000293944738389, holding: 0.241122643614, weak: 0.00373429897865, empty: 0.747380514712, closed_empty: 0.00373429897865, off_command: 0.00373429897865}
              2: {idle: 0.0002405002405, holding: 0.0152738161126, weak: 0.00305476322251, empty: 0.975321393979, closed_empty: 0.00305476322251, off_command: 0.00305476322251}
              4: {idle: 0.000512032770097, holding: 0.00883630304585, weak: 0.00176726060917, empty: 0.985349882357, closed_empty: 0.00176726060917, off_command: 0.00176726060917}
              8: {idle: 0.000369139904024, holding: 0.011196122564, weak: 0.0022392245128, empty: 0.981717063994, closed_empty: 0.0022392245128, off_command: 0.0022392245128}
              16: {idle: 0.000471475719, holding: 0.056153287881, weak: 0.0112306575762, empty: 0.909683263671, closed_empty: 0.0112306575762, off_command: 0.0112306575762}
              32: {idle: 0.000587889476778, holding: 0.0561467477822, weak: 0.0112293495564, empty: 0.909577314072, closed_empty: 0.0112293495564, off_command: 0.0112293495564}
            closed_empty:
              1: {idle: 0.136072161423, holding: 0.00145477469481, weak: 0.00145477469481, empty: 0.00145477469481, closed_empty: 0.858108739798, off_command: 0.00145477469481}
              2: {idle: 0.198585696581, holding: 0.00194355193893, weak: 0.00194355193893, empty: 0.00194355193893, closed_empty: 0.793640095663, off_command: 0.00194355193893}
              4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
              8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
              16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
              32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
            off_command:
              1: {idle: 0.302745098039, holding: 0.690714217324, weak: 4.47992098407e-05, empty: 0.00416632651519, closed_empty: 0.00228475970188, off_command: 4.47992098407e-05}
              2: {idle: 0.0720288115246, holding: 0.919266241578, weak: 5.96229239576e-05, empty: 0.00554493192805, closed_empty: 0.00304076912184, off_command: 5.96229239576e-05}
              4: {idle: 0.0551470588235, holding: 0.935989632939, weak: 6.07075906693e-05, empty: 0.00564580593224, closed_empty: 0.00309608712413, off_command: 6.07075906693e-05}
              8: {idle: 0.0352941176471, holding: 0.955656341179, weak: 6.19831587222e-05, empty: 0.00576443376117, closed_empty: 0.00316114109483, off_command: 6.19831587222e-05}
              16: {idle: 0.0180072028812, holding: 0.972781093933, weak: 6.3093857435e-05, empty: 0.00586772874146, closed_empty: 0.00321778672919, off_command: 6.3093857435e-05}
              32: {idle: 0.136165577342, holding: 0.855731118513, weak: 5.55020831829e-05, empty: 0.00516169373601, closed_empty: 0.00283060624233, off_command: 5.55020831829e-05}
          failure:
            idle:
              1: {idle: 0.872403866726, holding: 0.00439986666462, weak: 0.0307990666524, empty: 0.070397866634, closed_empty: 0.00439986666462, off_command: 0.0175994666585}
              2: {idle: 0.993208225855, holding: 4.38098302099e-07, weak: 3.06668811469e-06, empty: 7.00957283359e-06, closed_empty: 4.38098302099e-07, off_command: 0.00678082168747}
              4: {idle: 0.997667891061, holding: 8.0417549624e-05, weak: 0.000562922847368, empty: 0.00128668079398, closed_empty: 8.0417549624e-05, off_command: 0.000321670198496}
              8: {idle: 0.998799938741, holding: 3.72391362043e-09, weak: 2.6067395343e-08, empty: 5.95826179269e-08, closed_empty: 3.72391362043e-09, off_command: 0.00119996816072}
              16: {idle: 0.995986023577, holding: 2.65663066228e-09, weak: 1.8596414636e-08, empty: 0.00401394188634, closed_empty: 2.65663066228e-09, off_command: 1.06265226491e-08}
              32: {idle: 0.837714162506, holding: 1.32599053913e-06, weak: 0.0748926898267, empty: 0.0873851917237, closed_empty: 1.32599053913e-06, off_command: 5.30396215653e-06}
            holding:
              1: {idle: 0.014603500622, holding: 0.0937143536973, weak: 0.249904943193, empty: 0.579300966689, closed_empty: 0.0312381178991, off_command: 0.0312381178991}
              2: {idle: 0.0204268411128, holding: 0.136186251033, weak: 0.390508125023, empty: 0.416777526679, closed_empty: 0.0180506280766, off_command: 0.0180506280766}
              4: {idle: 0.00941351395715, holding: 0.0597658008599, weak: 0.24991432462, empty: 0.641062493323, closed_empty: 0.01992193362, off_command: 0.01992193362}
              8: {idle: 0.00360166509612, holding: 0.103765887543, weak: 0.29754414912, empty: 0.567581271227, closed_empty: 0.0137535135071, off_command: 0.0137535135071}
              16: {idle: 0.00381234206821, holding: 0.110687517548, weak: 0.295166713461, empty: 0.516541748557, closed_empty: 0.0368958391827, off_command: 0.0368958391827}
              32: {idle: 0.0167209718147, holding: 0.109253225354, weak: 0.291341934277, empty: 0.509848384985, closed_empty: 0.0364177417846, off_command: 0.0364177417846}
            weak:
              1: {idle: 0.000691742325984, holding: 0.000151039163846, weak: 0.972323577061, empty: 0.0265315631211, closed_empty: 0.000151039163846, off_command: 0.000151039163846}
              2: {idle: 0.000518806744488, holding: 0.000109098736846, weak: 0.989244450254, empty: 0.0099094467911, closed_empty: 0.000109098736846, off_command: 0.000109098736846}
              4: {idle: 0.000639624753478, holding: 0.000175893104093, weak: 0.982856311548, empty: 0.0159763843864, closed_empty: 0.000175893104093, off_command: 0.000175893104093}
              8: {idle: 0.000385889314082, holding: 0.000102487959458, weak: 0.989997657443, empty: 0.00930898936446, closed_empty: 0.000102487959458, off_command: 0.000102487959458}
              16: {idle: 0.000240683541257, holding: 6.26962663502e-05, weak: 0.999195050062, empty: 0.000376177598101, closed_empty: 6.26962663502e-05, off_command: 6.26962663502e-05}
              32: {idle: 0.00057645193832, holding: 0.000157135263284, weak: 0.998009330692, empty: 0.000942811579701, closed_empty: 0.000157135263284, off_command: 0.000157135263284}
            empty:
              1: {idle: 0.000293944738389, holding: 7.65369541551e-05, weak: 0.011037787516, empty: 0.988285582975, closed_empty: 0.000229610862465, off_command: 7.65369541551e-05}
              2: {idle: 0.0002405002405, holding: 6.26248527973e-05, weak: 0.0133593032597, empty: 0.981759220855, closed_empty: 0.00451572593935, off_command: 6.26248527973e-05}
              4: {idle: 0.000512032770097, holding: 0.000263073623661, weak: 0.00157844174197, empty: 0.978413778581, closed_empty: 0.0189695996599, off_command: 0.000263073623661}
              8: {idle: 0.000369139904024, holding: 0.000146144777463, weak: 0.000876868664777, empty: 0.998023267544, closed_empty: 0.000438434332389, off_command: 0.000146144777463}
              16: {idle: 0.000471475719, holding: 0.000152284192907, weak: 0.000913705157444, empty: 0.997853398159, closed_empty: 0.000456852578722, off_command: 0.000152284192907}
              32: {idle: 0.000587889476778, holding: 0.000192883739364, weak: 0.00115730243618, empty: 0.99729038939, closed_empty: 0.000578651218092, off_command: 0.000192883739364}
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
          success: {idle: 0.585828687818, holding: 0.413841980666, weak: 6.35874836836e-08, empty: 0.000325961379272, closed_empty: 3.24296166786e-06, off_command: 6.35874836836e-08}
          failure: {idle: 0.585828687818, holding: 0.00149520329308, weak: 0.198488237156, empty: 0.168210370471, closed_empty: 0.0310254683313, off_command: 0.0149520329308}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.986220757328, holding: 0.0121096068878, weak: 1.82594431553e-07, empty: 1.82594431553e-07, closed_empty: 0.00166908800051, off_command: 1.82594431553e-07}
              2: {idle: 0.999597030029, holding: 0.000208897509473, weak: 8.42332247205e-08, empty: 8.42332247205e-08, closed_empty: 0.000193819762248, off_command: 8.42332247205e-08}
              4: {idle: 0.999925289383, holding: 3.12336731163e-06, weak: 1.56168365582e-08, empty: 1.56168365582e-08, closed_empty: 7.15403990643e-05, off_command: 1.56168365582e-08}
              8: {idle: 0.999980148233, holding: 1.77247919155e-05, weak: 8.86239595773e-08, empty: 8.86239595773e-08, closed_empty: 1.86110315112e-06, off_command: 8.86239595773e-08}
              16: {idle: 0.999966814802, holding: 3.31166802416e-05, weak: 2.85489919805e-09, empty: 2.85489919805e-09, closed_empty: 5.99528831591e-08, off_command: 2.85489919805e-09}
              32: {idle: 0.997483249577, holding: 0.00233185730013, weak: 6.23294150094e-09, empty: 6.23294150094e-09, closed_empty: 0.000184874423807, off_command: 6.23294150094e-09}
            holding:
              1: {idle: 0.00135564385409, holding: 0.998643578372, weak: 9.7221795112e-08, empty: 4.8610897556e-07, closed_empty: 9.7221795112e-08, off_command: 9.7221795112e-08}
              2: {idle: 0.0010134807571, holding: 0.998986306751, weak: 2.65614571703e-08, empty: 1.32807285851e-07, closed_empty: 2.65614571703e-08, off_command: 2.65614571703e-08}
              4: {idle: 0.000248637028937, holding: 0.999733194837, weak: 7.18310025812e-09, empty: 1.81465846626e-05, closed_empty: 7.18310025812e-09, off_command: 7.18310025812e-09}
              8: {idle: 0.00263144423286, holding: 0.994772809386, weak: 2.00555760525e-09, empty: 0.00259574036479, closed_empty: 2.00555760525e-09, off_command: 2.00555760525e-09}
              16: {idle: 0.0787165755792, holding: 0.921283417943, weak: 8.09728675143e-10, empty: 4.04864337572e-09, closed_empty: 8.09728675143e-10, off_command: 8.09728675143e-10}
              32: {idle: 0.0167209718147, holding: 0.982779229285, weak: 9.89587665137e-08, empty: 0.000499502023729, closed_empty: 9.89587665137e-08, off_command: 9.89587665137e-08}
            weak:
              1: {idle: 0.00103761348898, holding: 0.989591498023, weak: 6.41841677275e-05, empty: 0.00596912759866, closed_empty: 0.0032733925541, off_command: 6.41841677275e-05}
              2: {idle: 0.000778210116732, holding: 0.98984846803, weak: 6.42008346108e-05, empty: 0.00597067761881, closed_empty: 0.00327424256515, off_command: 6.42008346108e-05}
              4: {idle: 0.000639624753478, holding: 0.989985753376, weak: 6.42097388362e-05, empty: 0.00597150571177, closed_empty: 0.00327469668065, off_command: 6.42097388362e-05}
              8: {idle: 0.000385889314082, holding: 0.99023710862, weak: 6.42260415501e-05, empty: 0.00597302186416, closed_empty: 0.00327552811906, off_command: 6.42260415501e-05}
              16: {idle: 0.000240683541257, holding: 0.990380952272, weak: 6.42353711423e-05, empty: 0.00597388951623, closed_empty: 0.00327600392826, off_command: 6.42353711423e-05}
              32: {idle: 0.00057645193832, holding: 0.990048333591, weak: 6.42137977423e-05, empty: 0.00597188319004, closed_empty: 0.00327490368486, off_command: 6.42137977423e-05}
            empty:
              1: {idle: 0.000610500610501, holding: 0.349442485329, weak: 0.00319951166018, empty: 0.64034847908, closed_empty: 0.00319951166018, off_command: 0.00319951166018}
              2: {idle: 0.000541125541126, holding: 0.0152692233124, weak: 0.00305384466249, empty: 0.975028117159, closed_empty: 0.00305384466249, off_command: 0.00305384466249}
              4: {idle: 0.000512032770097, holding: 0.00883630304585, weak: 0.00176726060917, empty: 0.985349882357, closed_empty: 0.00176726060917, off_command: 0.00176726060917}
              8: {idle: 0.000369139904024, holding: 0.011196122564, weak: 0.0022392245128, empty: 0.981717063994, closed_empty: 0.0022392245128, off_command: 0.0022392245128}
              16: {idle: 0.000471475719, holding: 0.056153287881, weak: 0.0112306575762, empty: 0.909683263671, closed_empty: 0.0112306575762, off_command: 0.0112306575762}
              32: {idle: 0.000587889476778, holding: 0.0561467477822, weak: 0.0112293495564, empty: 0.909577314072, closed_empty: 0.0112293495564, off_command: 0.0112293495564}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00626493502102, weak: 0.00626493502102, empty: 0.00626493502102, closed_empty: 0.862081162789, off_command: 0.00626493502102}
              2: {idle: 0.14658210007, holding: 0.00732416577805, weak: 0.00732416577805, empty: 0.00732416577805, closed_empty: 0.824121236817, off_command: 0.00732416577805}
              4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
              8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
              16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
              32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
            off_command:
              1: {idle: 0.211764705882, holding: 0.780841156817, weak: 5.06447760291e-05, empty: 0.00470996417071, closed_empty: 0.00258288357749, off_command: 5.06447760291e-05}
              2: {idle: 0.0840336134454, holding: 0.907374052165, weak: 5.8851605407e-05, empty: 0.00547319930285, closed_empty: 0.00300143187576, off_command: 5.8851605407e-05}
              4: {idle: 0.0735294117647, holding: 0.917779717901, weak: 5.95265091387e-05, empty: 0.0055359653499, closed_empty: 0.00303585196608, off_command: 5.95265091387e-05}
              8: {idle: 0.0588235294118, holding: 0.932347649931, weak: 6.04713743632e-05, empty: 0.00562383781577, closed_empty: 0.00308404009252, off_command: 6.04713743632e-05}
              16: {idle: 0.0420168067227, holding: 0.948996715109, weak: 6.15512203339e-05, empty: 0.00572426349106, closed_empty: 0.00313911223703, off_command: 6.15512203339e-05}
              32: {idle: 0.12091503268, holding: 0.870838603582, weak: 5.64819434156e-05, empty: 0.00525282073765, closed_empty: 0.0028805791142, off_command: 5.64819434156e-05}
          failure:
            idle:
              1: {idle: 0.986220757328, holding: 0.000475146299022, weak: 0.00332602409315, empty: 0.00760234078435, closed_empty: 0.000475146299022, off_command: 0.00190058519609}
              2: {idle: 0.999597030029, holding: 1.24305460988e-06, weak: 8.70138226918e-06, empty: 1.98888737581e-05, closed_empty: 1.24305460988e-06, off_command: 0.000371893606148}
              4: {idle: 0.999925289383, holding: 2.57622816846e-06, weak: 1.80335971793e-05, empty: 4.12196506954e-05, closed_empty: 2.57622816846e-06, off_command: 1.03049126739e-05}
              8: {idle: 0.999980148233, holding: 3.20523540419e-08, weak: 2.24366478293e-07, empty: 5.12837664671e-07, closed_empty: 3.20523540419e-08, off_command: 1.90504580944e-05}
              16: {idle: 0.999966814802, holding: 1.38825940126e-08, weak: 9.71781580882e-08, empty: 3.30047241001e-05, closed_empty: 1.38825940126e-08, off_command: 5.55303760504e-08}
              32: {idle: 0.997483249577, holding: 6.50944836506e-07, weak: 0.00115742108578, empty: 0.00135542366796, closed_empty: 6.50944836506e-07, off_command: 2.60377934602e-06}
            holding:
              1: {idle: 0.00135564385409, holding: 0.0949742671795, weak: 0.253264712479, empty: 0.587089198368, closed_empty: 0.0316580890598, off_command: 0.0316580890598}
              2: {idle: 0.0010134807571, holding: 0.13888521511, weak: 0.398247286599, empty: 0.425037300071, closed_empty: 0.0184083587313, off_command: 0.0184083587313}
              4: {idle: 0.000248637028937, holding: 0.0603187522852, weak: 0.252226524575, empty: 0.646993584588, closed_empty: 0.0201062507617, off_command: 0.0201062507617}
              8: {idle: 0.00263144423286, holding: 0.103866927283, weak: 0.297833876161, empty: 0.568133940949, closed_empty: 0.013766905687, off_command: 0.013766905687}
              16: {idle: 0.0787165755792, holding: 0.102364824936, weak: 0.272972866495, empty: 0.477702516366, closed_empty: 0.0341216083119, off_command: 0.0341216083119}
              32: {idle: 0.0167209718147, holding: 0.109253225354, weak: 0.291341934277, empty: 0.509848384985, closed_empty: 0.0364177417846, off_command: 0.0364177417846}
            weak:
              1: {idle: 0.00103761348898, holding: 0.000302130603946, weak: 0.944983685602, empty: 0.053072309097, closed_empty: 0.000302130603946, off_command: 0.000302130603946}
              2: {idle: 0.000778210116732, holding: 0.000218225788963, weak: 0.978745647056, empty: 0.0198214654604, closed_empty: 0.000218225788963, off_command: 0.000218225788963}
              4: {idle: 0.000639624753478, holding: 0.000175893104093, weak: 0.982856311548, empty: 0.0159763843864, closed_empty: 0.000175893104093, off_command: 0.000175893104093}
              8: {idle: 0.000385889314082, holding: 0.000102487959458, weak: 0.989997657443, empty: 0.00930898936446, closed_empty: 0.000102487959458, off_command: 0.000102487959458}
              16: {idle: 0.000240683541257, holding: 6.26962663502e-05, weak: 0.999195050062, empty: 0.000376177598101, closed_empty: 6.26962663502e-05, off_command: 6.26962663502e-05}
              32: {idle: 0.00057645193832, holding: 0.000157135263284, weak: 0.998009330692, empty: 0.000942811579701, closed_empty: 0.000157135263284, off_command: 0.000157135263284}
            empty:
              1: {idle: 0.000610500610501, holding: 0.000267921108682, weak: 0.0386382800481, empty: 0.959411613798, closed_empty: 0.000803763326046, off_command: 0.000267921108682}
              2: {idle: 0.000541125541126, holding: 0.000219205815934, weak: 0.0467615785195, empty: 0.936452485652, closed_empty: 0.0158063986558, off_command: 0.000219205815934}
              4: {idle: 0.000512032770097, holding: 0.000263073623661, weak: 0.00157844174197, empty: 0.978413778581, closed_empty: 0.0189695996599, off_command: 0.000263073623661}
              8: {idle: 0.000369139904024, holding: 0.000146144777463, weak: 0.000876868664777, empty: 0.998023267544, closed_empty: 0.000438434332389, off_command: 0.000146144777463}
              16: {idle: 0.000471475719, holding: 0.000152284192907, weak: 0.000913705157444, empty: 0.997853398159, closed_empty: 0.000456852578722, off_command: 0.000152284192907}
              32: {idle: 0.000587889476778, holding: 0.000192883739364, weak: 0.00115730243618, empty: 0.99729038939, closed_empty: 0.000578651218092, off_command: 0.000192883739364}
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
          success: {idle: 0.365754066645, holding: 0.633954656114, weak: 2.85219870971e-08, empty: 0.000289765576351, closed_empty: 1.45462134195e-06, off_command: 2.85219870971e-08}
          failure: {idle: 0.365754066645, holding: 0.0335908794776, weak: 0.348210608352, empty: 0.241040806645, closed_empty: 0.00769513843128, off_command: 0.00370850044881}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.989963267684, holding: 0.00882057785657, weak: 1.33000882243e-07, empty: 1.33000882243e-07, closed_empty: 0.00121575545716, off_command: 1.33000882243e-07}
              2: {idle: 0.999715234554, holding: 0.000147620906694, weak: 5.95248121358e-08, empty: 5.95248121358e-08, closed_empty: 0.000136965965322, off_command: 5.95248121358e-08}
              4: {idle: 0.999948117627, holding: 2.16900507752e-06, weak: 1.08450253876e-08, empty: 1.08450253876e-08, closed_empty: 4.96808326834e-05, off_command: 1.08450253876e-08}
              8: {idle: 0.999986343111, holding: 1.21936511762e-05, weak: 6.09682558811e-08, empty: 6.09682558811e-08, closed_empty: 1.2803333735e-06, off_command: 6.09682558811e-08}
              16: {idle: 0.999977281818, holding: 2.26712757209e-05, weak: 1.9544292001e-09, empty: 1.9544292001e-09, closed_empty: 4.10430132021e-08, off_command: 1.9544292001e-09}
              32: {idle: 0.997624243999, holding: 0.00220122103682, weak: 5.88375710313e-09, empty: 5.88375710313e-09, closed_empty: 0.000174517313229, off_command: 5.88375710313e-09}
            holding:
              1: {idle: 0.000865304587715, holding: 0.999134212557, weak: 6.03569366718e-08, empty: 3.01784683359e-07, closed_empty: 6.03569366718e-08, off_command: 6.03569366718e-08}
              2: {idle: 0.000629057021651, holding: 0.999370813943, weak: 1.612940304e-08, empty: 8.06470152e-08, closed_empty: 1.612940304e-08, off_command: 1.612940304e-08}
              4: {idle: 0.000152318179889, holding: 0.999836680428, weak: 4.3495993796e-09, empty: 1.098834355e-05, closed_empty: 4.3495993796e-09, off_command: 4.3495993796e-09}
              8: {idle: 0.00322977128661, holding: 0.996767070522, weak: 1.24864814692e-09, empty: 3.15444564292e-06, closed_empty: 1.24864814692e-09, off_command: 1.24864814692e-09}
              16: {idle: 0.0001125997266, holding: 0.999887396951, weak: 4.15272081115e-10, empty: 2.07636040558e-09, closed_empty: 4.15272081115e-10, off_command: 4.15272081115e-10}
              32: {idle: 0.031803431927, holding: 0.967245885752, weak: 2.81812500877e-10, empty: 0.000950681475944, closed_empty: 2.81812500877e-10, off_command: 2.81812500877e-10}
            weak:
              1: {idle: 0.00083009079118, holding: 0.989797074029, weak: 6.41975012342e-05, empty: 0.00597036761478, closed_empty: 0.00327407256294, off_command: 6.41975012342e-05}
              2: {idle: 0.000622568093385, holding: 0.990002650034, weak: 6.42108347409e-05, empty: 0.0059716076309, closed_empty: 0.00327475257178, off_command: 6.42108347409e-05}
              4: {idle: 0.000639624753478, holding: 0.989985753376, weak: 6.42097388362e-05, empty: 0.00597150571177, closed_empty: 0.00327469668065, off_command: 6.42097388362e-05}
              8: {idle: 0.000385889314082, holding: 0.99023710862, weak: 6.42260415501e-05, empty: 0.00597302186416, closed_empty: 0.00327552811906, off_command: 6.42260415501e-05}
              16: {idle: 0.000240683541257, holding: 0.990380952272, weak: 6.42353711423e-05, empty: 0.00597388951623, closed_empty: 0.00327600392826, off_command: 6.42353711423e-05}
              32: {idle: 0.00057645193832, holding: 0.990048333591, weak: 6.42137977423e-05, empty: 0.00597188319004, closed_empty: 0.00327490368486, off_command: 6.42137977423e-05}
            empty:
              1: {idle: 0.000496031746032, holding: 0.430775516236, weak: 0.00279969485872, empty: 0.560329367442, closed_empty: 0.00279969485872, off_command: 0.00279969485872}
              2: {idle: 0.000463821892393, holding: 0.0152704043182, weak: 0.00305408086363, empty: 0.975103531199, closed_empty: 0.00305408086363, off_command: 0.00305408086363}
              4: {idle: 0.000512032770097, holding: 0.00883630304585, weak: 0.00176726060917, empty: 0.985349882357, closed_empty: 0.00176726060917, off_command: 0.00176726060917}
              8: {idle: 0.000369139904024, holding: 0.011196122564, weak: 0.0022392245128, empty: 0.981717063994, closed_empty: 0.0022392245128, off_command: 0.0022392245128}
              16: {idle: 0.000471475719, holding: 0.056153287881, weak: 0.0112306575762, empty: 0.909683263671, closed_empty: 0.0112306575762, off_command: 0.0112306575762}
              32: {idle: 0.000587889476778, holding: 0.0561467477822, weak: 0.0112293495564, empty: 0.909577314072, closed_empty: 0.0112293495564, off_command: 0.0112293495564}
            closed_empty:
              1: {idle: 0.112859097127, holding: 0.00626493502102, weak: 0.00626493502102, empty: 0.00626493502102, closed_empty: 0.862081162789, off_command: 0.00626493502102}
              2: {idle: 0.14658210007, holding: 0.00732416577805, weak: 0.00732416577805, empty: 0.00732416577805, closed_empty: 0.824121236817, off_command: 0.00732416577805}
              4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
              8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
              16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
              32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
            off_command:
              1: {idle: 0.211764705882, holding: 0.780841156817, weak: 5.06447760291e-05, empty: 0.00470996417071, closed_empty: 0.00258288357749, off_command: 5.06447760291e-05}
              2: {idle: 0.0840336134454, holding: 0.907374052165, weak: 5.8851605407e-05, empty: 0.00547319930285, closed_empty: 0.00300143187576, off_command: 5.8851605407e-05}
              4: {idle: 0.0735294117647, holding: 0.917779717901, weak: 5.95265091387e-05, empty: 0.0055359653499, closed_empty: 0.00303585196608, off_command: 5.95265091387e-05}
              8: {idle: 0.0588235294118, holding: 0.932347649931, weak: 6.04713743632e-05, empty: 0.00562383781577, closed_empty: 0.00308404009252, off_command: 6.04713743632e-05}
              16: {idle: 0.0420168067227, holding: 0.948996715109, weak: 6.15512203339e-05, empty: 0.00572426349106, closed_empty: 0.00313911223703, off_command: 6.15512203339e-05}
              32: {idle: 0.12091503268, holding: 0.870838603582, weak: 5.64819434156e-05, empty: 0.00525282073765, closed_empty: 0.0028805791142, off_command: 5.64819434156e-05}
          failure:
            idle:
              1: {idle: 0.989963267684, holding: 0.000346094217806, weak: 0.00242265952464, empty: 0.0055375074849, closed_empty: 0.000346094217806, off_command: 0.00138437687122}
              2: {idle: 0.999715234554, holding: 8.78425257651e-07, weak: 6.14897680356e-06, empty: 1.40548041224e-05, closed_empty: 8.78425257651e-07, off_command: 0.000262804815011}
              4: {idle: 0.999948117627, holding: 1.78904733921e-06, weak: 1.25233313745e-05, empty: 2.86247574273e-05, closed_empty: 1.78904733921e-06, off_command: 7.15618935683e-06}
              8: {idle: 0.999986343111, holding: 2.20502010078e-08, weak: 1.54351407055e-07, empty: 3.52803216125e-07, closed_empty: 2.20502010078e-08, off_command: 1.3105634292e-05}
              16: {idle: 0.999977281818, holding: 9.50385468247e-09, weak: 6.65269827773e-08, empty: 2.25946319108e-05, closed_empty: 9.50385468247e-09, off_command: 3.80154187299e-08}
              32: {idle: 0.997624243999, holding: 6.14477338662e-07, weak: 0.00109257956837, empty: 0.00127948956892, closed_empty: 6.14477338662e-07, off_command: 2.45790935465e-06}
            holding:
              1: {idle: 0.000865304587715, holding: 0.0813671588211, weak: 0.21697909019, empty: 0.646543673854, closed_empty: 0.0271223862737, off_command: 0.0271223862737}
              2: {idle: 0.000629057021651, holding: 0.138938660049, weak: 0.398400537626, empty: 0.425200860263, closed_empty: 0.0184154425206, off_command: 0.0184154425206}
              4: {idle: 0.000152318179889, holding: 0.0603245635629, weak: 0.252250824785, empty: 0.647055917763, closed_empty: 0.0201081878543, off_command: 0.0201081878543}
              8: {idle: 0.00322977128661, holding: 0.069142368679, weak: 0.420155851917, empty: 0.489143238923, closed_empty: 0.00916438459749, off_command: 0.00916438459749}
              16: {idle: 0.0001125997266, holding: 0.11109860003, weak: 0.296262933414, empty: 0.518460133475, closed_empty: 0.0370328666768, off_command: 0.0370328666768}
              32: {idle: 0.031803431927, holding: 0.107577396453, weak: 0.286873057207, empty: 0.502027850112, closed_empty: 0.0358591321509, off_command: 0.0358591321509}
            weak:
              1: {idle: 0.00083009079118, holding: 0.000201392517137, weak: 0.963189090629, empty: 0.0353766410279, closed_empty: 0.000201392517137, off_command: 0.000201392517137}
              2: {idle: 0.000622568093385, holding: 0.000145468755872, weak: 0.985728087178, empty: 0.0132129384606, closed_empty: 0.000145468755872, off_command: 0.000145468755872}
              4: {idle: 0.000639624753478, holding: 0.000175893104093, weak: 0.982856311548, empty: 0.0159763843864, closed_empty: 0.000175893104093, off_command: 0.000175893104093}
              8: {idle: 0.000385889314082, holding: 0.000102487959458, weak: 0.989997657443, empty: 0.00930898936446, closed_empty: 0.000102487959458, off_command: 0.000102487959458}
              16: {idle: 0.000240683541257, holding: 6.26962663502e-05, weak: 0.999195050062, empty: 0.000376177598101, closed_empty: 6.26962663502e-05, off_command: 6.26962663502e-05}
              32: {idle: 0.00057645193832, holding: 0.000157135263284, weak: 0.998009330692, empty: 0.000942811579701, closed_empty: 0.000157135263284, off_command: 0.000157135263284}
            empty:
              1: {idle: 0.000496031746032, holding: 0.000200930602392, weak: 0.0289772348421, empty: 0.9695220804, closed_empty: 0.000602791807175, off_command: 0.000200930602392}
              2: {idle: 0.000463821892393, holding: 0.000164394826288, weak: 0.0350691497162, empty: 0.95228412734, closed_empty: 0.0118541113984, off_command: 0.000164394826288}
              4: {idle: 0.000512032770097, holding: 0.000263073623661, weak: 0.00157844174197, empty: 0.978413778581, closed_empty: 0.0189695996599, off_command: 0.000263073623661}
              8: {idle: 0.000369139904024, holding: 0.000146144777463, weak: 0.000876868664777, empty: 0.998023267544, closed_empty: 0.000438434332389, off_command: 0.000146144777463}
              16: {idle: 0.000471475719, holding: 0.000152284192907, weak: 0.000913705157444, empty: 0.997853398159, closed_empty: 0.000456852578722, off_command: 0.000152284192907}
              32: {idle: 0.000587889476778, holding: 0.000192883739364, weak: 0.00115730243618, empty: 0.99729038939, closed_empty: 0.000578651218092, off_command: 0.000192883739364}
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
          1: {idle: 0.932252056864, holding: 0.0595389005318, weak: 8.97755955138e-07, empty: 8.97755955138e-07, closed_empty: 0.00820634933586, off_command: 8.97755955138e-07}
          2: {idle: 0.996440431919, holding: 0.00184526133368, weak: 7.44060151698e-07, empty: 7.44060151698e-07, closed_empty: 0.00171207456652, off_command: 7.44060151698e-07}
          4: {idle: 0.998754823052, holding: 5.20561218604e-05, weak: 2.60280609302e-07, empty: 2.60280609302e-07, closed_empty: 0.0011923399844, off_command: 2.60280609302e-07}
          8: {idle: 0.999358126202, holding: 0.000573101605272, weak: 2.86550802636e-06, empty: 2.86550802636e-06, closed_empty: 6.01756685536e-05, off_command: 2.86550802636e-06}
          16: {idle: 0.997887209072, holding: 0.00210842864205, weak: 1.81761915609e-07, empty: 1.81761915609e-07, closed_empty: 3.8170002278e-06, off_command: 1.81761915609e-07}
          32: {idle: 0.929321258961, holding: 0.0654863258453, weak: 1.75041773818e-07, empty: 1.75041773818e-07, closed_empty: 0.00519189006857, off_command: 1.75041773818e-07}
        holding:
          1: {idle: 0.00677821927044, holding: 0.993214776537, weak: 8.7552406418e-07, empty: 4.3776203209e-06, closed_empty: 8.7552406418e-07, off_command: 8.7552406418e-07}
          2: {idle: 0.00912132681393, holding: 0.990875059103, weak: 4.51760346582e-07, empty: 2.25880173291e-06, closed_empty: 4.51760346582e-07, off_command: 4.51760346582e-07}
          4: {idle: 0.00422682949192, holding: 0.995173549793, weak: 2.3707089138e-07, empty: 0.000598909502424, closed_empty: 2.3707089138e-07, off_command: 2.3707089138e-07}
          8: {idle: 0.00262717827327, holding: 0.997046482289, weak: 1.2902419736e-07, empty: 0.000325952365521, closed_empty: 1.2902419736e-07, off_command: 1.2902419736e-07}
          16: {idle: 0.0106594407848, holding: 0.989339933504, weak: 7.82139555785e-08, empty: 3.91069777893e-07, closed_empty: 7.82139555785e-08, off_command: 7.82139555785e-08}
          32: {idle: 0.0167209718147, holding: 0.982779229285, weak: 9.89587665137e-08, empty: 0.000499502023729, closed_empty: 9.89587665137e-08, off_command: 9.89587665137e-08}
        weak:
          1: {idle: 0.00103761348898, holding: 0.989591498023, weak: 6.41841677275e-05, empty: 0.00596912759866, closed_empty: 0.0032733925541, off_command: 6.41841677275e-05}
          2: {idle: 0.000778210116732, holding: 0.98984846803, weak: 6.42008346108e-05, empty: 0.00597067761881, closed_empty: 0.00327424256515, off_command: 6.42008346108e-05}
          4: {idle: 0.000639624753478, holding: 0.989985753376, weak: 6.42097388362e-05, empty: 0.00597150571177, closed_empty: 0.00327469668065, off_command: 6.42097388362e-05}
          8: {idle: 0.000385889314082, holding: 0.99023710862, weak: 6.42260415501e-05, empty: 0.00597302186416, closed_empty: 0.00327552811906, off_command: 6.42260415501e-05}
          16: {idle: 0.000240683541257, holding: 0.990380952272, weak: 6.42353711423e-05, empty: 0.00597388951623, closed_empty: 0.00327600392826, off_command: 6.42353711423e-05}
          32: {idle: 0.00057645193832, holding: 0.990048333591, weak: 6.42137977423e-05, empty: 0.00597188319004, closed_empty: 0.00327490368486, off_command: 6.42137977423e-05}
        empty:
          1: {idle: 0.000661375661376, holding: 0.241034021648, weak: 0.00373292647829, empty: 0.747105823255, closed_empty: 0.00373292647829, off_command: 0.00373292647829}
          2: {idle: 0.000541125541126, holding: 0.0152692233124, weak: 0.00305384466249, empty: 0.975028117159, closed_empty: 0.00305384466249, off_command: 0.00305384466249}
          4: {idle: 0.000512032770097, holding: 0.00883630304585, weak: 0.00176726060917, empty: 0.985349882357, closed_empty: 0.00176726060917, off_command: 0.00176726060917}
          8: {idle: 0.000369139904024, holding: 0.011196122564, weak: 0.0022392245128, empty: 0.981717063994, closed_empty: 0.0022392245128, off_command: 0.0022392245128}
          16: {idle: 0.000471475719, holding: 0.056153287881, weak: 0.0112306575762, empty: 0.909683263671, closed_empty: 0.0112306575762, off_command: 0.0112306575762}
          32: {idle: 0.000587889476778, holding: 0.0561467477822, weak: 0.0112293495564, empty: 0.909577314072, closed_empty: 0.0112293495564, off_command: 0.0112293495564}
        closed_empty:
          1: {idle: 0.112859097127, holding: 0.00626493502102, weak: 0.00626493502102, empty: 0.00626493502102, closed_empty: 0.862081162789, off_command: 0.00626493502102}
          2: {idle: 0.14658210007, holding: 0.00732416577805, weak: 0.00732416577805, empty: 0.00732416577805, closed_empty: 0.824121236817, off_command: 0.00732416577805}
          4: {idle: 0.0418604651163, holding: 0.0273754152824, weak: 0.0273754152824, empty: 0.0273754152824, closed_empty: 0.848637873754, off_command: 0.0273754152824}
          8: {idle: 0.0299003322259, holding: 0.027717133365, weak: 0.027717133365, empty: 0.027717133365, closed_empty: 0.859231134314, off_command: 0.027717133365}
          16: {idle: 0.0214669051878, holding: 0.0279580884232, weak: 0.0279580884232, empty: 0.0279580884232, closed_empty: 0.866700741119, off_command: 0.0279580884232}
          32: {idle: 0.0239202657807, holding: 0.0278879924063, weak: 0.0278879924063, empty: 0.0278879924063, closed_empty: 0.864527764594, off_command: 0.0278879924063}
        off_command:
          1: {idle: 0.211764705882, holding: 0.780841156817, weak: 5.06447760291e-05, empty: 0.00470996417071, closed_empty: 0.00258288357749, off_command: 5.06447760291e-05}
          2: {idle: 0.0840336134454, holding: 0.907374052165, weak: 5.8851605407e-05, empty: 0.00547319930285, closed_empty: 0.00300143187576, off_command: 5.8851605407e-05}
          4: {idle: 0.0735294117647, holding: 0.917779717901, weak: 5.95265091387e-05, empty: 0.0055359653499, closed_empty: 0.00303585196608, off_command: 5.95265091387e-05}
          8: {idle: 0.0588235294118, holding: 0.932347649931, weak: 6.04713743632e-05, empty: 0.00562383781577, closed_empty: 0.00308404009252, off_command: 6.04713743632e-05}
          16: {idle: 0.0420168067227, holding: 0.948996715109, weak: 6.15512203339e-05, empty: 0.00572426349106, closed_empty: 0.00313911223703, off_command: 6.15512203339e-05}
          32: {idle: 0.12091503268, holding: 0.870838603582, weak: 5.64819434156e-05, empty: 0.00525282073765, closed_empty: 0.0028805791142, off_command: 5.64819434156e-05}
      failure:
        idle:
          1: {idle: 0.932252056864, holding: 0.00233613597019, weak: 0.0163529517913, empty: 0.0373781755231, closed_empty: 0.00233613597019, off_command: 0.00934454388077}
          2: {idle: 0.996440431919, holding: 1.09803157206e-05, weak: 7.68622100444e-05, empty: 0.00017568505153, closed_empty: 1.09803157206e-05, off_command: 0.00328506018764}
          4: {idle: 0.998754823052, holding: 4.29371361411e-05, weak: 0.000300559952987, empty: 0.000686994178257, closed_empty: 4.29371361411e-05, off_command: 0.000171748544564}
          8: {idle: 0.999358126202, holding: 1.03635944736e-06, weak: 7.25451613153e-06, empty: 1.65817511578e-05, closed_empty: 1.03635944736e-06, off_command: 0.000615964811721}
          16: {idle: 0.997887209072, holding: 8.83858485471e-07, weak: 6.1870093983e-06, empty: 0.00210130076771, closed_empty: 8.83858485471e-07, off_command: 3.53543394188e-06}
          32: {idle: 0.929321258961, holding: 1.82807008252e-05, weak: 0.032504242159, empty: 0.0380648146753, closed_empty: 1.82807008252e-05, off_command: 7.31228033008e-05}
        holding:
          1: {idle: 0.00677821927044, holding: 0.0944585629419, weak: 0.251889501178, empty: 0.583901341315, closed_empty: 0.0314861876473, off_command: 0.0314861876473}
          2: {idle: 0.00912132681393, holding: 0.137758012769, weak: 0.395015083131, empty: 0.421587666937, closed_empty: 0.0182589551749, off_command: 0.0182589551749}
          4: {idle: 0.00422682949192, holding: 0.0600787330018, weak: 0.25122286937, empty: 0.644419079469, closed_empty: 0.0200262443339, off_command: 0.0200262443339}
          8: {idle: 0.00262717827327, holding: 0.103867371544, weak: 0.297835150061, empty: 0.56813637098, closed_empty: 0.013766964571, off_command: 0.013766964571}
          16: {idle: 0.0106594407848, holding: 0.109926728802, weak: 0.293137943471, empty: 0.512991401075, closed_empty: 0.0366422429339, off_command: 0.0366422429339}
          32: {idle: 0.0167209718147, holding: 0.109253225354, weak: 0.291341934277, empty: 0.509848384985, closed_empty: 0.0364177417846, off_command: 0.0364177417846}
        weak:
          1: {idle: 0.00103761348898, holding: 0.000302130603946, weak: 0.944983685602, empty: 0.053072309097, closed_empty: 0.000302130603946, off_command: 0.000302130603946}
          2: {idle: 0.000778210116732, holding: 0.000218225788963, weak: 0.978745647056, empty: 0.0198214654604, closed_empty: 0.000218225788963, off_command: 0.000218225788963}
          4: {idle: 0.000639624753478, holding: 0.000175893104093, weak: 0.982856311548, empty: 0.0159763843864, closed_empty: 0.000175893104093, off_command: 0.000175893104093}
          8: {idle: 0.000385889314082, holding: 0.000102487959458, weak: 0.989997657443, empty: 0.00930898936446, closed_empty: 0.000102487959458, off_command: 0.000102487959458}
          16: {idle: 0.000240683541257, holding: 6.26962663502e-05, weak: 0.999195050062, empty: 0.000376177598101, closed_empty: 6.26962663502e-05, off_command: 6.26962663502e-05}
          32: {idle: 0.00057645193832, holding: 0.000157135263284, weak: 0.998009330692, empty: 0.000942811579701, closed_empty: 0.000157135263284, off_command: 0.000157135263284}
        empty:
          1: {idle: 0.000661375661376, holding: 0.000267907469855, weak: 0.0386363131228, empty: 0.959362773867, closed_empty: 0.000803722409566, off_command: 0.000267907469855}
          2: {idle: 0.000541125541126, holding: 0.000219205815934, weak: 0.0467615785195, empty: 0.936452485652, closed_empty: 0.0158063986558, off_command: 0.000219205815934}
          4: {idle: 0.000512032770097, holding: 0.000263073623661, weak: 0.00157844174197, empty: 0.978413778581, closed_empty: 0.0189695996599, off_command: 0.000263073623661}
          8: {idle: 0.000369139904024, holding: 0.000146144777463, weak: 0.000876868664777, empty: 0.998023267544, closed_empty: 0.000438434332389, off_command: 0.000146144777463}
          16: {idle: 0.000471475719, holding: 0.000152284192907, weak: 0.000913705157444, empty: 0.997853398159, closed_empty: 0.000456852578722, off_command: 0.000152284192907}
          32: {idle: 0.000587889476778, holding: 0.000192883739364, weak: 0.00115730243618, empty: 0.99729038939, closed_empty: 0.000578651218092, off_command: 0.000192883739364}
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
      success: {no_reference: 0.00924982162878, consistent: 0.979605263213, common_shift: 0.000109263874097, partial_shift: 0.0110356512838}
      failure: {no_reference: 0.00924982162878, consistent: 0.00227671431261, common_shift: 0.975951535339, partial_shift: 0.0125219287194}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0338983050847, pose: 0.00847457627119, held: 0.364406779661, grip: 0.127118644068, still: 0.169491525424, seen: 0.296610169492}
      failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
    by_action:  # the emissions within these actions
      move-to-loc:
        onset: 0.267928367928
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.000636977448719, consistent: 0.999348928345, common_shift: 1.38178492375e-07, partial_shift: 1.39560277299e-05}
          failure: {no_reference: 0.000636977448719, consistent: 0.0323482471624, common_shift: 0.837474937084, partial_shift: 0.129539838305}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.601514312096, consistent: 0.398008578271, common_shift: 0.000238554816664, partial_shift: 0.000238554816664}
              2: {no_reference: 0.876577408433, consistent: 0.122660370837, common_shift: 0.000381110364572, partial_shift: 0.000381110364572}
              4: {no_reference: 0.923484148969, consistent: 0.07589663419, common_shift: 0.00030960842054, partial_shift: 0.00030960842054}
              8: {no_reference: 0.993844259772, consistent: 0.00543153549508, common_shift: 0.000362102366339, partial_shift: 0.000362102366339}
              16: {no_reference: 0.996306555863, consistent: 0.00325892129705, common_shift: 0.000217261419803, partial_shift: 0.000217261419803}
              32: {no_reference: 0.995477415343, consistent: 0.00399051587394, common_shift: 0.000266034391596, partial_shift: 0.000266034391596}
            consistent:
              1: {no_reference: 3.60332519804e-07, consistent: 0.999406718298, common_shift: 1.22735592122e-08, partial_shift: 0.000592909095793}
              2: {no_reference: 2.80935521198e-05, consistent: 0.999896413133, common_shift: 3.43602682624e-09, partial_shift: 7.54898792666e-05}
              4: {no_reference: 3.21320892351e-08, consistent: 0.999972100827, common_shift: 1.05714227382e-09, partial_shift: 2.78659840449e-05}
              8: {no_reference: 0.00221567877758, consistent: 0.997759087587, common_shift: 1.68203806775e-06, partial_shift: 2.3551597732e-05}
              16: {no_reference: 0.00131243801485, consistent: 0.998684295844, common_shift: 1.23901785052e-10, partial_shift: 3.26601749914e-06}
              32: {no_reference: 4.05487378311e-07, consistent: 0.999999390782, common_shift: 4.61699666831e-11, partial_shift: 2.03684419075e-07}
            common_shift:
              1: {no_reference: 1.16443325942e-05, consistent: 0.266620314096, common_shift: 0.600057884523, partial_shift: 0.133310157048}
              2: {no_reference: 8.76078671865e-06, consistent: 0.388915511683, common_shift: 0.499995619607, partial_shift: 0.111080107923}
              4: {no_reference: 2.62468913838e-05, consistent: 0.33332458437, common_shift: 0.499986876554, partial_shift: 0.166662292185}
              8: {no_reference: 1.40934395039e-05, consistent: 0.33332863552, common_shift: 0.49999295328, partial_shift: 0.16666431776}
              16: {no_reference: 8.24806892086e-06, consistent: 0.333330583977, common_shift: 0.499995875966, partial_shift: 0.166665291989}
              32: {no_reference: 9.27465260629e-06, consistent: 0.333330241782, common_shift: 0.499995362674, partial_shift: 0.166665120891}
            partial_shift:
              1: {no_reference: 0.00037529393138, consistent: 0.339139690855, common_shift: 0.000181868892858, partial_shift: 0.660303146321}
              2: {no_reference: 0.000307333259701, consistent: 0.115127171284, common_shift: 0.000188497418117, partial_shift: 0.884376998039}
              4: {no_reference: 0.000370290012295, consistent: 0.0504768528953, common_shift: 0.000157062198971, partial_shift: 0.948995794893}
              8: {no_reference: 0.000415066929542, consistent: 0.0378532054733, common_shift: 0.000117782851916, partial_shift: 0.961613944745}
              16: {no_reference: 0.000381861575179, consistent: 0.00345501594492, common_shift: 0.000107969248279, partial_shift: 0.996055153232}
              32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
          failure:
            no_reference:
              1: {no_reference: 0.601514312096, consistent: 0.000915708206597, common_shift: 0.392533584561, partial_shift: 0.00503639513628}
              2: {no_reference: 0.876577408433, consistent: 0.000283621428342, common_shift: 0.121579052282, partial_shift: 0.00155991785588}
              4: {no_reference: 0.923484148969, consistent: 0.000175831139865, common_shift: 0.075372948622, partial_shift: 0.000967071269255}
              8: {no_reference: 0.993844259772, consistent: 1.41457071492e-05, common_shift: 0.00606379313129, partial_shift: 7.78013893206e-05}
              16: {no_reference: 0.996306555863, consistent: 8.48742428952e-06, common_shift: 0.00363827587878, partial_shift: 4.66808335924e-05}
              32: {no_reference: 0.995477415343, consistent: 1.03927644362e-05, common_shift: 0.0044550316883, partial_shift: 5.71602043988e-05}
            consistent:
              1: {no_reference: 3.60332519804e-07, consistent: 0.290678730018, common_shift: 0.68850914811, partial_shift: 0.0208117615388}
              2: {no_reference: 2.80935521198e-05, consistent: 0.116329895331, common_shift: 0.858239669122, partial_shift: 0.0254023419945}
              4: {no_reference: 3.21320892351e-08, consistent: 0.0158072009468, common_shift: 0.861241150599, partial_shift: 0.122951616322}
              8: {no_reference: 0.00221567877758, consistent: 0.00558733564945, common_shift: 0.986609649924, partial_shift: 0.00558733564945}
              16: {no_reference: 0.00131243801485, consistent: 0.0818596362283, common_shift: 0.834968289529, partial_shift: 0.0818596362283}
              32: {no_reference: 4.05487378311e-07, consistent: 0.0819671798781, common_shift: 0.836065234756, partial_shift: 0.0819671798781}
            common_shift:
              1: {no_reference: 1.16443325942e-05, consistent: 1.71920822795e-06, common_shift: 0.926954090667, partial_shift: 0.0730325457917}
              2: {no_reference: 8.76078671865e-06, consistent: 1.29662008559e-06, common_shift: 0.999976976392, partial_shift: 1.29662008559e-05}
              4: {no_reference: 2.62468913838e-05, consistent: 6.68591609016e-06, common_shift: 0.987554688372, partial_shift: 0.0124123788202}
              8: {no_reference: 1.40934395039e-05, consistent: 3.56291059739e-06, common_shift: 0.999946714544, partial_shift: 3.56291059739e-05}
              16: {no_reference: 8.24806892086e-06, consistent: 2.07761114423e-06, common_shift: 0.999968898208, partial_shift: 2.07761114423e-05}
              32: {no_reference: 9.27465260629e-06, consistent: 2.33768502148e-06, common_shift: 0.999965010812, partial_shift: 2.33768502148e-05}
            partial_shift:
              1: {no_reference: 0.00037529393138, consistent: 0.00811409419047, common_shift: 0.246414533104, partial_shift: 0.745096078774}
              2: {no_reference: 0.000307333259701, consistent: 0.131039956635, common_shift: 0.0582070338508, partial_shift: 0.810445676255}
              4: {no_reference: 0.000370290012295, consistent: 0.015342078005, common_shift: 0.5608418436, partial_shift: 0.423445788382}
              8: {no_reference: 0.000415066929542, consistent: 0.0605809050346, common_shift: 0.33319497769, partial_shift: 0.605809050346}
              16: {no_reference: 0.000381861575179, consistent: 0.0605829174803, common_shift: 0.333206046142, partial_shift: 0.605829174803}
              32: {no_reference: 0.000812471436551, consistent: 0.0605568199129, common_shift: 0.333062509521, partial_shift: 0.605568199129}
        detection:
          success: {effect: 0.00884303610906, pose: 0.00221075902727, held: 0.616801768607, grip: 0.250552689757, still: 0.0442151805453, seen: 0.0773765659543}
          failure: {effect: 0.003125, pose: 0.98125, held: 0.003125, grip: 0.003125, still: 0.00625, seen: 0.003125}
      move-to-obj:
        onset: 0.132903328556
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.000206841385562, consistent: 0.99867968313, common_shift: 4.40623903901e-08, partial_shift: 0.00111343142236}
          failure: {no_reference: 0.000206841385562, consistent: 0.0186053673715, common_shift: 0.925160853622, partial_shift: 0.056026937621}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.601514312096, consistent: 0.398008578271, common_shift: 0.000238554816664, partial_shift: 0.000238554816664}
              2: {no_reference: 0.876577408433, consistent: 0.122660370837, common_shift: 0.000381110364572, partial_shift: 0.000381110364572}
              4: {no_reference: 0.923484148969, consistent: 0.07589663419, common_shift: 0.00030960842054, partial_shift: 0.00030960842054}
              8: {no_reference: 0.993844259772, consistent: 0.00543153549508, common_shift: 0.000362102366339, partial_shift: 0.000362102366339}
              16: {no_reference: 0.996306555863, consistent: 0.00325892129705, common_shift: 0.000217261419803, partial_shift: 0.000217261419803}
              32: {no_reference: 0.995477415343, consistent: 0.00399051587394, common_shift: 0.000266034391596, partial_shift: 0.000266034391596}
            consistent:
              1: {no_reference: 1.23435707476e-07, consistent: 0.999807124721, common_shift: 3.98999140378e-09, partial_shift: 0.000192747853702}
              2: {no_reference: 0.00179159524587, consistent: 0.998185026838, common_shift: 1.06402994809e-09, partial_shift: 2.33768525041e-05}
              4: {no_reference: 9.4105540727e-09, consistent: 0.999991997293, common_shift: 3.03227453132e-10, partial_shift: 7.99299354512e-06}
              8: {no_reference: 3.16987949791e-06, consistent: 0.997837992094, common_shift: 3.99211006238e-07, partial_shift: 0.00215843881546}
              16: {no_reference: 1.90693779122e-06, consistent: 0.999997376542, common_shift: 2.71813492074e-11, partial_shift: 7.16493003912e-07}
              32: {no_reference: 0.000405242182098, consistent: 0.999594647481, common_shift: 2.50048485755e-11, partial_shift: 1.10311928339e-07}
            common_shift:
              1: {no_reference: 9.89768270504e-06, consistent: 0.266620779794, common_shift: 0.600058932626, partial_shift: 0.133310389897}
              2: {no_reference: 7.18833782043e-06, consistent: 0.388916123238, common_shift: 0.499996405831, partial_shift: 0.111080282593}
              4: {no_reference: 2.62468913838e-05, consistent: 0.33332458437, common_shift: 0.499986876554, partial_shift: 0.166662292185}
              8: {no_reference: 1.40934395039e-05, consistent: 0.33332863552, common_shift: 0.49999295328, partial_shift: 0.16666431776}
              16: {no_reference: 8.24806892086e-06, consistent: 0.333330583977, common_shift: 0.499995875966, partial_shift: 0.166665291989}
              32: {no_reference: 9.27465260629e-06, consistent: 0.333330241782, common_shift: 0.499995362674, partial_shift: 0.166665120891}
            partial_shift:
              1: {no_reference: 0.000258014577824, consistent: 0.150703209165, common_shift: 8.08169215813e-05, partial_shift: 0.848957959336}
              2: {no_reference: 0.000358555469652, consistent: 0.243400417546, common_shift: 0.000125635970743, partial_shift: 0.756115391014}
              4: {no_reference: 0.000509148766905, consistent: 0.050469841146, common_shift: 0.000157040381431, partial_shift: 0.948863969706}
              8: {no_reference: 0.000415066929542, consistent: 0.0378532054733, common_shift: 0.000117782851916, partial_shift: 0.961613944745}
              16: {no_reference: 0.000381861575179, consistent: 0.00345501594492, common_shift: 0.000107969248279, partial_shift: 0.996055153232}
              32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
          failure:
            no_reference:
              1: {no_reference: 0.601514312096, consistent: 0.000915708206597, common_shift: 0.392533584561, partial_shift: 0.00503639513628}
              2: {no_reference: 0.876577408433, consistent: 0.000283621428342, common_shift: 0.121579052282, partial_shift: 0.00155991785588}
              4: {no_reference: 0.923484148969, consistent: 0.000175831139865, common_shift: 0.075372948622, partial_shift: 0.000967071269255}
              8: {no_reference: 0.993844259772, consistent: 1.41457071492e-05, common_shift: 0.00606379313129, partial_shift: 7.78013893206e-05}
              16: {no_reference: 0.996306555863, consistent: 8.48742428952e-06, common_shift: 0.00363827587878, partial_shift: 4.66808335924e-05}
              32: {no_reference: 0.995477415343, consistent: 1.03927644362e-05, common_shift: 0.0044550316883, partial_shift: 5.71602043988e-05}
            consistent:
              1: {no_reference: 1.23435707476e-07, consistent: 0.339125409378, common_shift: 0.636594062661, partial_shift: 0.0242804045252}
              2: {no_reference: 0.00179159524587, consistent: 0.0232439672162, common_shift: 0.868518808473, partial_shift: 0.106445629065}
              4: {no_reference: 9.4105540727e-09, consistent: 0.0594843309792, common_shift: 0.816744688411, partial_shift: 0.123770971199}
              8: {no_reference: 3.16987949791e-06, consistent: 0.00808931039816, common_shift: 0.983818209324, partial_shift: 0.00808931039816}
              16: {no_reference: 1.90693779122e-06, consistent: 0.0819670568084, common_shift: 0.836063979445, partial_shift: 0.0819670568084}
              32: {no_reference: 0.000405242182098, consistent: 0.0819339965425, common_shift: 0.835726764733, partial_shift: 0.0819339965425}
            common_shift:
              1: {no_reference: 9.89768270504e-06, consistent: 1.43267445012e-06, common_shift: 0.994683486612, partial_shift: 0.0053051830313}
              2: {no_reference: 7.18833782043e-06, consistent: 1.037296661e-06, common_shift: 0.999981401399, partial_shift: 1.037296661e-05}
              4: {no_reference: 2.62468913838e-05, consistent: 6.68591609016e-06, common_shift: 0.987554688372, partial_shift: 0.0124123788202}
              8: {no_reference: 1.40934395039e-05, consistent: 3.56291059739e-06, common_shift: 0.999946714544, partial_shift: 3.56291059739e-05}
              16: {no_reference: 8.24806892086e-06, consistent: 2.07761114423e-06, common_shift: 0.999968898208, partial_shift: 2.07761114423e-05}
              32: {no_reference: 9.27465260629e-06, consistent: 2.33768502148e-06, common_shift: 0.999965010812, partial_shift: 2.33768502148e-05}
            partial_shift:
              1: {no_reference: 0.000258014577824, consistent: 0.00811504616346, common_shift: 0.389305853305, partial_shift: 0.602321085953}
              2: {no_reference: 0.000358555469652, consistent: 0.0517534037167, common_shift: 0.26368733698, partial_shift: 0.684200703834}
              4: {no_reference: 0.000509148766905, consistent: 0.0268507676798, common_shift: 0.481551132949, partial_shift: 0.491088950605}
              8: {no_reference: 0.000415066929542, consistent: 0.0605809050346, common_shift: 0.33319497769, partial_shift: 0.605809050346}
              16: {no_reference: 0.000381861575179, consistent: 0.0605829174803, common_shift: 0.333206046142, partial_shift: 0.605829174803}
              32: {no_reference: 0.000812471436551, consistent: 0.0605568199129, common_shift: 0.333062509521, partial_shift: 0.605568199129}
        detection:
          success: {effect: 0.00472999605834, pose: 0.00118249901458, held: 0.0508474576271, grip: 0.0177374852188, still: 0.256208119827, seen: 0.669294442255}
          failure: {effect: 0.00234375, pose: 0.9609375, held: 0.00234375, grip: 0.00234375, still: 0.0296875, seen: 0.00234375}
      observe:
        onset: 0.000946275946276
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.00530286974075, consistent: 0.910588666086, common_shift: 0.000788521876717, partial_shift: 0.0833199422968}
          failure: {no_reference: 0.00530286974075, consistent: 3.74481328157e-06, common_shift: 0.988915875858, partial_shift: 0.0057775095881}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.667928593413, consistent: 0.331673815226, common_shift: 0.000198795680554, partial_shift: 0.000198795680554}
              2: {no_reference: 0.834384938956, consistent: 0.165277011779, common_shift: 0.000169024632464, partial_shift: 0.000169024632464}
              4: {no_reference: 0.948989432646, consistent: 0.0505977561267, common_shift: 0.000206405613693, partial_shift: 0.000206405613693}
              8: {no_reference: 0.996922129886, consistent: 0.00271576774754, common_shift: 0.000181051183169, partial_shift: 0.000181051183169}
              16: {no_reference: 0.998522622345, consistent: 0.00130356851882, common_shift: 8.69045679214e-05, partial_shift: 8.69045679214e-05}
              32: {no_reference: 0.995477415343, consistent: 0.00399051587394, common_shift: 0.000266034391596, partial_shift: 0.000266034391596}
            consistent:
              1: {no_reference: 2.5121774268e-07, consistent: 0.94163346043, common_shift: 8.18237317216e-09, partial_shift: 0.0583662801703}
              2: {no_reference: 1.97857312595e-05, consistent: 0.980166833935, common_shift: 2.30880058257e-09, partial_shift: 0.0198133780251}
              4: {no_reference: 2.00990846244e-08, consistent: 0.993759031465, common_shift: 6.40426443227e-10, partial_shift: 0.00624094779562}
              8: {no_reference: 0.0024051776559, consistent: 0.990352441932, common_shift: 0.00120572263453, partial_shift: 0.0060366577777}
              16: {no_reference: 6.51615052897e-06, consistent: 0.997035373194, common_shift: 9.31394244163e-11, partial_shift: 0.00295811056277}
              32: {no_reference: 8.17692168011e-07, consistent: 0.999998770216, common_shift: 9.33892317178e-11, partial_shift: 4.11997945349e-07}
            common_shift:
              1: {no_reference: 5.42338778358e-06, consistent: 0.213295466961, common_shift: 0.68005137617, partial_shift: 0.106647733481}
              2: {no_reference: 2.15650134613e-06, consistent: 0.42594589244, common_shift: 0.499998921749, partial_shift: 0.074053029309}
              4: {no_reference: 8.50101745224e-07, consistent: 0.333333049966, common_shift: 0.499999574949, partial_shift: 0.166666524983}
              8: {no_reference: 2.4510329572e-07, consistent: 0.333333251632, common_shift: 0.499999877448, partial_shift: 0.166666625816}
              16: {no_reference: 8.39498108994e-08, consistent: 0.33333330535, common_shift: 0.499999958025, partial_shift: 0.166666652675}
              32: {no_reference: 1.06147669314e-07, consistent: 0.333333297951, common_shift: 0.499999946926, partial_shift: 0.166666648975}
            partial_shift:
              1: {no_reference: 8.78347498974e-05, consistent: 0.343221969662, common_shift: 2.02041935203e-05, partial_shift: 0.656669991394}
              2: {no_reference: 8.43659928592e-05, consistent: 0.126981744488, common_shift: 1.75299986256e-05, partial_shift: 0.87291635952}
              4: {no_reference: 6.36435958632e-05, consistent: 0.0552032415882, common_shift: 1.08300621331e-05, partial_shift: 0.944722284754}
              8: {no_reference: 4.36912557413e-05, consistent: 0.0437687194514, common_shift: 6.54335676478e-06, partial_shift: 0.956181045936}
              16: {no_reference: 3.6805934957e-05, consistent: 0.000174934459776, common_shift: 5.46670186801e-06, partial_shift: 0.999782792903}
              32: {no_reference: 0.000138293010477, consistent: 0.000717358920595, common_shift: 2.24174662686e-05, partial_shift: 0.999121930603}
          failure:
            no_reference:
              1: {no_reference: 0.667928593413, consistent: 0.000763090172164, common_shift: 0.327111320468, partial_shift: 0.0041969959469}
              2: {no_reference: 0.834384938956, consistent: 0.00038057846276, common_shift: 0.163141301036, partial_shift: 0.00209318154518}
              4: {no_reference: 0.948989432646, consistent: 0.00011722075991, common_shift: 0.0502486324146, partial_shift: 0.000644714179504}
              8: {no_reference: 0.996922129886, consistent: 7.0728535746e-06, common_shift: 0.00303189656565, partial_shift: 3.89006946603e-05}
              16: {no_reference: 0.998522622345, consistent: 3.39496971581e-06, common_shift: 0.00145531035151, partial_shift: 1.8672333437e-05}
              32: {no_reference: 0.995477415343, consistent: 1.03927644362e-05, common_shift: 0.0044550316883, partial_shift: 5.71602043988e-05}
            consistent:
              1: {no_reference: 2.5121774268e-07, consistent: 0.25868775319, common_shift: 0.704891339323, partial_shift: 0.0364206562687}
              2: {no_reference: 1.97857312595e-05, consistent: 0.0698852948258, common_shift: 0.860209624617, partial_shift: 0.0698852948258}
              4: {no_reference: 2.00990846244e-08, consistent: 0.047421642013, common_shift: 0.833723484461, partial_shift: 0.118854853427}
              8: {no_reference: 0.0024051776559, consistent: 0.0181646972872, common_shift: 0.96126542777, partial_shift: 0.0181646972872}
              16: {no_reference: 6.51615052897e-06, consistent: 0.0819666790041, common_shift: 0.836060125841, partial_shift: 0.0819666790041}
              32: {no_reference: 8.17692168011e-07, consistent: 0.0819671460908, common_shift: 0.836064890126, partial_shift: 0.0819671460908}
            common_shift:
              1: {no_reference: 5.42338778358e-06, consistent: 7.58476139892e-07, common_shift: 0.938361804898, partial_shift: 0.0616320132384}
              2: {no_reference: 2.15650134613e-06, consistent: 2.92785979502e-07, common_shift: 0.999994622853, partial_shift: 2.92785979502e-06}
              4: {no_reference: 8.50101745224e-07, consistent: 1.10056185927e-07, common_shift: 0.987449047083, partial_shift: 0.0125499927587}
              8: {no_reference: 2.4510329572e-07, consistent: 3.12535979349e-08, common_shift: 0.999999411107, partial_shift: 3.12535979349e-07}
              16: {no_reference: 8.39498108994e-08, consistent: 1.06271665344e-08, common_shift: 0.999999799151, partial_shift: 1.06271665344e-07}
              32: {no_reference: 1.06147669314e-07, consistent: 1.34543015719e-08, common_shift: 0.999999745855, partial_shift: 1.34543015719e-07}
            partial_shift:
              1: {no_reference: 8.78347498974e-05, consistent: 0.00516444541126, common_shift: 0.611428351618, partial_shift: 0.383319368221}
              2: {no_reference: 8.43659928592e-05, consistent: 0.038822218056, common_shift: 0.072778935265, partial_shift: 0.888314480686}
              4: {no_reference: 6.36435958632e-05, consistent: 0.0179054502256, common_shift: 0.487835303431, partial_shift: 0.494195602747}
              8: {no_reference: 4.36912557413e-05, consistent: 0.0606034126512, common_shift: 0.333318769581, partial_shift: 0.606034126512}
              16: {no_reference: 3.6805934957e-05, consistent: 0.0606038299433, common_shift: 0.333321064688, partial_shift: 0.606038299433}
              32: {no_reference: 0.000138293010477, consistent: 0.0605976792115, common_shift: 0.333287235663, partial_shift: 0.605976792115}
      pick-up:
        onset: 0.000528154016526
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.0237444373686, consistent: 0.973430739166, common_shift: 3.42521575685e-08, partial_shift: 0.00282478921359}
          failure: {no_reference: 0.0237444373686, consistent: 0.00224340611865, common_shift: 0.96167342286, partial_shift: 0.0123387336526}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.81344644506, consistent: 0.186218087767, common_shift: 0.000167733586324, partial_shift: 0.000167733586324}
              2: {no_reference: 0.955119057612, consistent: 0.0446037712136, common_shift: 0.000138585587117, partial_shift: 0.000138585587117}
              4: {no_reference: 0.982996477549, consistent: 0.0168659187089, common_shift: 6.8801871231e-05, partial_shift: 6.8801871231e-05}
              8: {no_reference: 0.999230532472, consistent: 0.000678941936885, common_shift: 4.52627957924e-05, partial_shift: 4.52627957924e-05}
              16: {no_reference: 0.999726411545, consistent: 0.000241401577559, common_shift: 1.6093438504e-05, partial_shift: 1.6093438504e-05}
              32: {no_reference: 0.999630809416, consistent: 0.000325756397873, common_shift: 2.17170931915e-05, partial_shift: 2.17170931915e-05}
            consistent:
              1: {no_reference: 1.59968248702e-07, consistent: 0.999750758887, common_shift: 5.1560161955e-09, partial_shift: 0.000249075989085}
              2: {no_reference: 1.16360021366e-05, consistent: 0.999958724371, common_shift: 1.34902740813e-09, partial_shift: 2.96382773817e-05}
              4: {no_reference: 1.14515300439e-08, consistent: 0.997634691535, common_shift: 3.6358721667e-10, partial_shift: 0.0023652966502}
              8: {no_reference: 0.000606705769012, consistent: 0.998177377222, common_shift: 4.48449202338e-07, partial_shift: 0.00121546855939}
              16: {no_reference: 0.00215390100135, consistent: 0.997845331974, common_shift: 2.90972536161e-11, partial_shift: 7.66995725262e-07}
              32: {no_reference: 9.29864017056e-08, consistent: 0.999828480804, common_shift: 1.05633102172e-11, partial_shift: 0.000171426199191}
            common_shift:
              1: {no_reference: 4.94884135252e-05, consistent: 0.266610223978, common_shift: 0.60003517562, partial_shift: 0.133305111989}
              2: {no_reference: 3.50431468746e-05, consistent: 0.388905289976, common_shift: 0.499982478427, partial_shift: 0.11107718845}
              4: {no_reference: 2.62468913838e-05, consistent: 0.33332458437, common_shift: 0.499986876554, partial_shift: 0.166662292185}
              8: {no_reference: 1.40934395039e-05, consistent: 0.33332863552, common_shift: 0.49999295328, partial_shift: 0.16666431776}
              16: {no_reference: 8.24806892086e-06, consistent: 0.333330583977, common_shift: 0.499995875966, partial_shift: 0.166665291989}
              32: {no_reference: 9.27465260629e-06, consistent: 0.333330241782, common_shift: 0.499995362674, partial_shift: 0.166665120891}
            partial_shift:
              1: {no_reference: 0.000294873803227, consistent: 0.335607080336, common_shift: 7.27308793286e-05, partial_shift: 0.664025314981}
              2: {no_reference: 0.000330974279678, consistent: 0.0511511296658, common_shift: 8.37496115664e-05, partial_shift: 0.948434146443}
              4: {no_reference: 0.00033943251127, consistent: 0.0252327786396, common_shift: 7.85135259425e-05, partial_shift: 0.974349275323}
              8: {no_reference: 0.000207533464771, consistent: 0.0126168621695, common_shift: 3.92582342757e-05, partial_shift: 0.987136346131}
              16: {no_reference: 0.00017969956479, consistent: 0.00106301569382, common_shift: 3.32192404318e-05, partial_shift: 0.998724065501}
              32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
          failure:
            no_reference:
              1: {no_reference: 0.81344644506, consistent: 0.000428694496224, common_shift: 0.183767040715, partial_shift: 0.00235781972923}
              2: {no_reference: 0.955119057612, consistent: 0.000103135064851, common_shift: 0.0442105644663, partial_shift: 0.000567242856683}
              4: {no_reference: 0.982996477549, consistent: 3.90735866366e-05, common_shift: 0.0167495441382, partial_shift: 0.000214904726501}
              8: {no_reference: 0.999230532472, consistent: 1.76821339365e-06, common_shift: 0.000757974141412, partial_shift: 9.72517366508e-06}
              16: {no_reference: 0.999726411545, consistent: 6.2869809552e-07, common_shift: 0.000269501916946, partial_shift: 3.45783952536e-06}
              32: {no_reference: 0.999630809416, consistent: 8.48388933563e-07, common_shift: 0.000363676056188, partial_shift: 4.6661391346e-06}
            consistent:
              1: {no_reference: 1.59968248702e-07, consistent: 0.258687776795, common_shift: 0.704891403644, partial_shift: 0.0364206595921}
              2: {no_reference: 1.16360021366e-05, consistent: 0.0698858643833, common_shift: 0.860216635231, partial_shift: 0.0698858643833}
              4: {no_reference: 1.14515300439e-08, consistent: 0.047421642423, common_shift: 0.833723491671, partial_shift: 0.118854854455}
              8: {no_reference: 0.000606705769012, consistent: 0.0181974447481, common_shift: 0.962998404735, partial_shift: 0.0181974447481}
              16: {no_reference: 0.00215390100135, consistent: 0.0817906638523, common_shift: 0.834264771294, partial_shift: 0.0817906638523}
              32: {no_reference: 9.29864017056e-08, consistent: 0.0819672054929, common_shift: 0.836065496028, partial_shift: 0.0819672054929}
            common_shift:
              1: {no_reference: 4.94884135252e-05, consistent: 1.28941267722e-05, common_shift: 0.95219076014, partial_shift: 0.0477468573199}
              2: {no_reference: 3.50431468746e-05, consistent: 9.07637467763e-06, common_shift: 0.999865116732, partial_shift: 9.07637467763e-05}
              4: {no_reference: 2.62468913838e-05, consistent: 6.68591609016e-06, common_shift: 0.987554688372, partial_shift: 0.0124123788202}
              8: {no_reference: 1.40934395039e-05, consistent: 3.56291059739e-06, common_shift: 0.999946714544, partial_shift: 3.56291059739e-05}
              16: {no_reference: 8.24806892086e-06, consistent: 2.07761114423e-06, common_shift: 0.999968898208, partial_shift: 2.07761114423e-05}
              32: {no_reference: 9.27465260629e-06, consistent: 2.33768502148e-06, common_shift: 0.999965010812, partial_shift: 2.33768502148e-05}
            partial_shift:
              1: {no_reference: 0.000294873803227, consistent: 0.0142039494069, common_shift: 0.431355549884, partial_shift: 0.554145626906}
              2: {no_reference: 0.000330974279678, consistent: 0.0776461726967, common_shift: 0.145561126057, partial_shift: 0.776461726967}
              4: {no_reference: 0.00033943251127, consistent: 0.026855327013, common_shift: 0.481632901636, partial_shift: 0.49117233884}
              8: {no_reference: 0.000207533464771, consistent: 0.0605934828203, common_shift: 0.333264155512, partial_shift: 0.605934828203}
              16: {no_reference: 0.00017969956479, consistent: 0.0605951697233, common_shift: 0.333273433478, partial_shift: 0.605951697233}
              32: {no_reference: 0.000812471436551, consistent: 0.0605568199129, common_shift: 0.333062509521, partial_shift: 0.605568199129}
        detection:
          success: {effect: 0.0240677966102, pose: 0.00101694915254, held: 0.603728813559, grip: 0.135254237288, still: 0.140338983051, seen: 0.095593220339}
          failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
      stack:
        onset: 0.00136810980184
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.00301401581422, consistent: 0.991398628737, common_shift: 6.25434933649e-08, partial_shift: 0.0055872929048}
          failure: {no_reference: 0.00301401581422, consistent: 0.00229104400809, common_shift: 0.982094198133, partial_shift: 0.0126007420445}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.85822450864, consistent: 0.141263654933, common_shift: 0.000255918213606, partial_shift: 0.000255918213606}
              2: {no_reference: 0.778478848193, consistent: 0.221327834145, common_shift: 9.6658831293e-05, partial_shift: 9.6658831293e-05}
              4: {no_reference: 0.722144091673, consistent: 0.27764774165, common_shift: 0.000104083338278, partial_shift: 0.000104083338278}
              8: {no_reference: 0.993844259772, consistent: 0.00543153549508, common_shift: 0.000362102366339, partial_shift: 0.000362102366339}
              16: {no_reference: 0.996306555863, consistent: 0.00325892129705, common_shift: 0.000217261419803, partial_shift: 0.000217261419803}
              32: {no_reference: 0.995477415343, consistent: 0.00399051587394, common_shift: 0.000266034391596, partial_shift: 0.000266034391596}
            consistent:
              1: {no_reference: 3.75504415375e-07, consistent: 0.966433160465, common_shift: 1.24084333274e-08, partial_shift: 0.033566451622}
              2: {no_reference: 2.9056759621e-05, consistent: 0.999895891485, common_shift: 3.415929513e-09, partial_shift: 7.50483391313e-05}
              4: {no_reference: 2.95110426812e-08, consistent: 0.996916982228, common_shift: 9.43992489948e-10, partial_shift: 0.00308298731735}
              8: {no_reference: 9.37902539238e-06, consistent: 0.99518820734, common_shift: 1.18298526842e-06, partial_shift: 0.00480123064963}
              16: {no_reference: 5.75386255547e-06, consistent: 0.997383390962, common_shift: 8.22056969975e-11, partial_shift: 0.00261085509313}
              32: {no_reference: 1.20414193737e-07, consistent: 0.999999819213, common_shift: 1.36818899608e-11, partial_shift: 6.03593203268e-08}
            common_shift:
              1: {no_reference: 4.94884135252e-05, consistent: 0.266610223978, common_shift: 0.60003517562, partial_shift: 0.133305111989}
              2: {no_reference: 3.50431468746e-05, consistent: 0.388905289976, common_shift: 0.499982478427, partial_shift: 0.11107718845}
              4: {no_reference: 2.62468913838e-05, consistent: 0.33332458437, common_shift: 0.499986876554, partial_shift: 0.166662292185}
              8: {no_reference: 1.40934395039e-05, consistent: 0.33332863552, common_shift: 0.49999295328, partial_shift: 0.16666431776}
              16: {no_reference: 8.24806892086e-06, consistent: 0.333330583977, common_shift: 0.499995875966, partial_shift: 0.166665291989}
              32: {no_reference: 9.27465260629e-06, consistent: 0.333330241782, common_shift: 0.499995362674, partial_shift: 0.166665120891}
            partial_shift:
              1: {no_reference: 0.000229346291399, consistent: 0.525411795121, common_shift: 5.19509688629e-05, partial_shift: 0.474306907619}
              2: {no_reference: 0.000330974279678, consistent: 0.0511511296658, common_shift: 8.37496115664e-05, partial_shift: 0.948434146443}
              4: {no_reference: 0.00033943251127, consistent: 0.0252327786396, common_shift: 7.85135259425e-05, partial_shift: 0.974349275323}
              8: {no_reference: 0.000207533464771, consistent: 0.0126168621695, common_shift: 3.92582342757e-05, partial_shift: 0.987136346131}
              16: {no_reference: 0.000190930787589, consistent: 0.00115159867576, common_shift: 3.59874586176e-05, partial_shift: 0.998621483078}
              32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
          failure:
            no_reference:
              1: {no_reference: 0.85822450864, consistent: 0.000325795843799, common_shift: 0.139657818375, partial_shift: 0.0017918771409}
              2: {no_reference: 0.778478848193, consistent: 0.000509048989217, common_shift: 0.218212333377, partial_shift: 0.00279976944069}
              4: {no_reference: 0.722144091673, consistent: 0.000638504576776, common_shift: 0.273705628578, partial_shift: 0.00351177517227}
              8: {no_reference: 0.993844259772, consistent: 1.41457071492e-05, common_shift: 0.00606379313129, partial_shift: 7.78013893206e-05}
              16: {no_reference: 0.996306555863, consistent: 8.48742428952e-06, common_shift: 0.00363827587878, partial_shift: 4.66808335924e-05}
              32: {no_reference: 0.995477415343, consistent: 1.03927644362e-05, common_shift: 0.0044550316883, partial_shift: 5.71602043988e-05}
            consistent:
              1: {no_reference: 3.75504415375e-07, consistent: 0.258687721039, common_shift: 0.704891251715, partial_shift: 0.0364206517421}
              2: {no_reference: 2.9056759621e-05, consistent: 0.0698846469045, common_shift: 0.860201649431, partial_shift: 0.0698846469045}
              4: {no_reference: 2.95110426812e-08, consistent: 0.0474216415666, common_shift: 0.833723476614, partial_shift: 0.118854852308}
              8: {no_reference: 9.37902539238e-06, consistent: 0.0182083211673, common_shift: 0.96357397864, partial_shift: 0.0182083211673}
              16: {no_reference: 5.75386255547e-06, consistent: 0.0819667414867, common_shift: 0.836060763164, partial_shift: 0.0819667414867}
              32: {no_reference: 1.20414193737e-07, consistent: 0.0819672032447, common_shift: 0.836065473096, partial_shift: 0.0819672032447}
            common_shift:
              1: {no_reference: 4.94884135252e-05, consistent: 1.28941267722e-05, common_shift: 0.95219076014, partial_shift: 0.0477468573199}
              2: {no_reference: 3.50431468746e-05, consistent: 9.07637467763e-06, common_shift: 0.999865116732, partial_shift: 9.07637467763e-05}
              4: {no_reference: 2.62468913838e-05, consistent: 6.68591609016e-06, common_shift: 0.987554688372, partial_shift: 0.0124123788202}
              8: {no_reference: 1.40934395039e-05, consistent: 3.56291059739e-06, common_shift: 0.999946714544, partial_shift: 3.56291059739e-05}
              16: {no_reference: 8.24806892086e-06, consistent: 2.07761114423e-06, common_shift: 0.999968898208, partial_shift: 2.07761114423e-05}
              32: {no_reference: 9.27465260629e-06, consistent: 2.33768502148e-06, common_shift: 0.999965010812, partial_shift: 2.33768502148e-05}
            partial_shift:
              1: {no_reference: 0.000229346291399, consistent: 0.0142048804309, common_shift: 0.431383823877, partial_shift: 0.554181949401}
              2: {no_reference: 0.000330974279678, consistent: 0.0776461726967, common_shift: 0.145561126057, partial_shift: 0.776461726967}
              4: {no_reference: 0.00033943251127, consistent: 0.026855327013, common_shift: 0.481632901636, partial_shift: 0.49117233884}
              8: {no_reference: 0.000207533464771, consistent: 0.0605934828203, common_shift: 0.333264155512, partial_shift: 0.605934828203}
              16: {no_reference: 0.000190930787589, consistent: 0.0605944890432, common_shift: 0.333269689737, partial_shift: 0.605944890432}
              32: {no_reference: 0.000812471436551, consistent: 0.0605568199129, common_shift: 0.333062509521, partial_shift: 0.605568199129}
        detection:
          success: {effect: 0.110169491525, pose: 0.00254237288136, held: 0.209322033898, grip: 0.18813559322, still: 0.200847457627, seen: 0.288983050847}
          failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        no_reference:
          1: {no_reference: 0.75189289012, consistent: 0.247211396132, common_shift: 0.00044785687381, partial_shift: 0.00044785687381}
          2: {no_reference: 0.876577408433, consistent: 0.122660370837, common_shift: 0.000381110364572, partial_shift: 0.000381110364572}
          4: {no_reference: 0.923484148969, consistent: 0.07589663419, common_shift: 0.00030960842054, partial_shift: 0.00030960842054}
          8: {no_reference: 0.993844259772, consistent: 0.00543153549508, common_shift: 0.000362102366339, partial_shift: 0.000362102366339}
          16: {no_reference: 0.996306555863, consistent: 0.00325892129705, common_shift: 0.000217261419803, partial_shift: 0.000217261419803}
          32: {no_reference: 0.995477415343, consistent: 0.00399051587394, common_shift: 0.000266034391596, partial_shift: 0.000266034391596}
        consistent:
          1: {no_reference: 4.45911493257e-06, consistent: 0.98635834712, common_shift: 2.8229190887e-07, partial_shift: 0.0136369114732}
          2: {no_reference: 0.00063561661671, consistent: 0.99615587533, common_shift: 1.46033058707e-07, partial_shift: 0.0032083620205}
          4: {no_reference: 1.22101939093e-06, consistent: 0.997964484943, common_shift: 7.7171387178e-08, partial_shift: 0.00203421686662}
          8: {no_reference: 0.000739770627824, consistent: 0.996478384427, common_shift: 0.000185433804876, partial_shift: 0.0025964111408}
          16: {no_reference: 0.000829994673627, consistent: 0.998546990432, common_shift: 2.36342056445e-08, partial_shift: 0.000622991260221}
          32: {no_reference: 6.78684499449e-05, consistent: 0.999864136452, common_shift: 1.54092294953e-08, partial_shift: 6.79796886073e-05}
        common_shift:
          1: {no_reference: 4.94884135252e-05, consistent: 0.266610223978, common_shift: 0.60003517562, partial_shift: 0.133305111989}
          2: {no_reference: 3.50431468746e-05, consistent: 0.388905289976, common_shift: 0.499982478427, partial_shift: 0.11107718845}
          4: {no_reference: 2.62468913838e-05, consistent: 0.33332458437, common_shift: 0.499986876554, partial_shift: 0.166662292185}
          8: {no_reference: 1.40934395039e-05, consistent: 0.33332863552, common_shift: 0.49999295328, partial_shift: 0.16666431776}
          16: {no_reference: 8.24806892086e-06, consistent: 0.333330583977, common_shift: 0.499995875966, partial_shift: 0.166665291989}
          32: {no_reference: 9.27465260629e-06, consistent: 0.333330241782, common_shift: 0.499995362674, partial_shift: 0.166665120891}
        partial_shift:
          1: {no_reference: 0.000516029155647, consistent: 0.339091944035, common_shift: 0.000181843287889, partial_shift: 0.660210183521}
          2: {no_reference: 0.000537833204477, consistent: 0.115100626319, common_shift: 0.000188453956115, partial_shift: 0.884173086521}
          4: {no_reference: 0.000509148766905, consistent: 0.050469841146, common_shift: 0.000157040381431, partial_shift: 0.948863969706}
          8: {no_reference: 0.000415066929542, consistent: 0.0378532054733, common_shift: 0.000117782851916, partial_shift: 0.961613944745}
          16: {no_reference: 0.000381861575179, consistent: 0.00345501594492, common_shift: 0.000107969248279, partial_shift: 0.996055153232}
          32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
      failure:
        no_reference:
          1: {no_reference: 0.75189289012, consistent: 0.000570142726649, common_shift: 0.244401182157, partial_shift: 0.00313578499657}
          2: {no_reference: 0.876577408433, consistent: 0.000283621428342, common_shift: 0.121579052282, partial_shift: 0.00155991785588}
          4: {no_reference: 0.923484148969, consistent: 0.000175831139865, common_shift: 0.075372948622, partial_shift: 0.000967071269255}
          8: {no_reference: 0.993844259772, consistent: 1.41457071492e-05, common_shift: 0.00606379313129, partial_shift: 7.78013893206e-05}
          16: {no_reference: 0.996306555863, consistent: 8.48742428952e-06, common_shift: 0.00363827587878, partial_shift: 4.66808335924e-05}
          32: {no_reference: 0.995477415343, consistent: 1.03927644362e-05, common_shift: 0.0044550316883, partial_shift: 5.71602043988e-05}
        consistent:
          1: {no_reference: 4.45911493257e-06, consistent: 0.258686664658, common_shift: 0.704888373212, partial_shift: 0.0364205030143}
          2: {no_reference: 0.00063561661671, consistent: 0.0698422564513, common_shift: 0.859679870481, partial_shift: 0.0698422564513}
          4: {no_reference: 1.22101939093e-06, consistent: 0.0474215850633, common_shift: 0.833722483225, partial_shift: 0.118854710692}
          8: {no_reference: 0.000739770627824, consistent: 0.0181950218377, common_shift: 0.962870185697, partial_shift: 0.0181950218377}
          16: {no_reference: 0.000829994673627, consistent: 0.0818991807645, common_shift: 0.835371643797, partial_shift: 0.0818991807645}
          32: {no_reference: 6.78684499449e-05, consistent: 0.0819616501271, common_shift: 0.836008831296, partial_shift: 0.0819616501271}
        common_shift:
          1: {no_reference: 4.94884135252e-05, consistent: 1.28941267722e-05, common_shift: 0.95219076014, partial_shift: 0.0477468573199}
          2: {no_reference: 3.50431468746e-05, consistent: 9.07637467763e-06, common_shift: 0.999865116732, partial_shift: 9.07637467763e-05}
          4: {no_reference: 2.62468913838e-05, consistent: 6.68591609016e-06, common_shift: 0.987554688372, partial_shift: 0.0124123788202}
          8: {no_reference: 1.40934395039e-05, consistent: 3.56291059739e-06, common_shift: 0.999946714544, partial_shift: 3.56291059739e-05}
          16: {no_reference: 8.24806892086e-06, consistent: 2.07761114423e-06, common_shift: 0.999968898208, partial_shift: 2.07761114423e-05}
          32: {no_reference: 9.27465260629e-06, consistent: 2.33768502148e-06, common_shift: 0.999965010812, partial_shift: 2.33768502148e-05}
        partial_shift:
          1: {no_reference: 0.000516029155647, consistent: 0.0142008072009, common_shift: 0.431260125157, partial_shift: 0.554023038486}
          2: {no_reference: 0.000537833204477, consistent: 0.0776301055751, common_shift: 0.14553100547, partial_shift: 0.776301055751}
          4: {no_reference: 0.000509148766905, consistent: 0.0268507676798, common_shift: 0.481551132949, partial_shift: 0.491088950605}
          8: {no_reference: 0.000415066929542, consistent: 0.0605809050346, common_shift: 0.33319497769, partial_shift: 0.605809050346}
          16: {no_reference: 0.000381861575179, consistent: 0.0605829174803, common_shift: 0.333206046142, partial_shift: 0.605829174803}
          32: {no_reference: 0.000812471436551, consistent: 0.0605568199129, common_shift: 0.333062509521, partial_shift: 0.605568199129}
  external:
    prior: 0.0619834710744
    onset: 0.0524109014675
    recovery: 0.0243902439024
    tick_onset: 0.11963190184
    evidence_weight: 1
    cpt:
      success: {no_reference: 0.289877215401, as_expected: 0.654082090271, displaced: 0.0041392026717, gone: 0.0327907048531, all_shifted: 0.0191107868034}
      failure: {no_reference: 0.289877215401, as_expected: 0.194469167523, displaced: 0.205330477411, gone: 0.309805934432, all_shifted: 0.000517205232774}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0408163265306, pose: 0.34693877551, held: 0.183673469388, grip: 0.102040816327, still: 0.0408163265306, seen: 0.285714285714}
      failure: {effect: 0.0232558139535, pose: 0.0232558139535, held: 0.325581395349, grip: 0.0232558139535, still: 0.418604651163, seen: 0.186046511628}
    by_action:  # the emissions within these actions
      move-to-obj:
        onset: 0.045756995716
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.000289039002294, as_expected: 0.974446859812, displaced: 0.000409131575921, gone: 0.0199609388966, all_shifted: 0.00489403071271}
          failure: {no_reference: 0.000289039002294, as_expected: 0.406590935336, displaced: 0.476301684578, gone: 0.116805514138, all_shifted: 1.28269453073e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.996585008575, as_expected: 0.00260525119044, displaced: 7.04121943362e-05, gone: 0.000704121943362, all_shifted: 3.52060971681e-05}
              2: {no_reference: 0.998252547289, as_expected: 0.00133310825345, displaced: 3.6029952796e-05, gone: 0.00036029952796, all_shifted: 1.8014976398e-05}
              4: {no_reference: 0.975551852932, as_expected: 0.0244357394434, displaced: 1.07892385727e-06, gone: 1.07892385727e-05, all_shifted: 5.39461928636e-07}
              8: {no_reference: 0.974879549294, as_expected: 0.0244139021194, displaced: 8.62649588782e-07, gone: 0.000705254612591, all_shifted: 4.31324794391e-07}
              16: {no_reference: 0.991154414222, as_expected: 0.00340985971269, displaced: 4.20324428346e-07, gone: 0.00543509557843, all_shifted: 2.10162214173e-07}
              32: {no_reference: 0.998566915761, as_expected: 2.14574012205e-05, displaced: 0.000468899144976, gone: 0.000942437728053, all_shifted: 2.89964881359e-07}
            as_expected:
              1: {no_reference: 4.43060887721e-05, as_expected: 0.864803427668, displaced: 0.000110492370622, gone: 0.129811413051, all_shifted: 0.00523036082187}
              2: {no_reference: 0.000214744163924, as_expected: 0.958111086198, displaced: 8.93542931749e-06, gone: 0.0400747226846, all_shifted: 0.00159051152382}
              4: {no_reference: 2.8004862279e-05, as_expected: 0.969007959968, displaced: 0.000910709113791, gone: 0.0246038613532, all_shifted: 0.00544946470287}
              8: {no_reference: 0.000149853145068, as_expected: 0.996461042388, displaced: 1.37220601945e-06, gone: 0.00226010930376, all_shifted: 0.00112762295667}
              16: {no_reference: 1.54721723042e-05, as_expected: 0.999982585023, displaced: 9.57573631675e-07, gone: 9.84081377575e-07, all_shifted: 1.15012947086e-09}
              32: {no_reference: 6.97659107707e-08, as_expected: 0.999980279288, displaced: 2.10140545001e-09, gone: 1.9646838607e-05, all_shifted: 2.00588702047e-09}
            displaced:
              1: {no_reference: 0.0187215382021, as_expected: 0.328835676154, displaced: 0.483202849234, gone: 0.000803428169814, all_shifted: 0.16843650824}
              2: {no_reference: 0.00581065759637, as_expected: 0.0889614269779, displaced: 0.901657834828, gone: 0.00119002686578, all_shifted: 0.00238005373156}
              4: {no_reference: 0.00297015357867, as_expected: 0.0560450899107, displaced: 0.937398093185, gone: 0.00119555444185, all_shifted: 0.0023911088837}
              8: {no_reference: 0.00339816677845, as_expected: 0.0430646247, displaced: 0.950781243453, gone: 0.000918655022745, all_shifted: 0.00183731004549}
              16: {no_reference: 0.000801068090788, as_expected: 0.0206900224901, displaced: 0.975242063763, gone: 0.00108894855211, all_shifted: 0.00217789710422}
              32: {no_reference: 0.00349854227405, as_expected: 0.138200932093, displaced: 0.836479325828, gone: 0.00727373326807, all_shifted: 0.0145474665361}
            gone:
              1: {no_reference: 0.00135385852665, as_expected: 0.769590439202, displaced: 2.57914711237e-07, gone: 0.209001965617, all_shifted: 0.020053478739}
              2: {no_reference: 0.000430666809219, as_expected: 0.543404504817, displaced: 1.32589686595e-06, gone: 0.433853198874, all_shifted: 0.0223103036028}
              4: {no_reference: 0.00666363294023, as_expected: 0.617073350317, displaced: 1.95856685268e-05, gone: 0.367273360869, all_shifted: 0.00897007020504}
              8: {no_reference: 0.0006460475491, as_expected: 0.234084725932, displaced: 0.000126670966656, gone: 0.679324585867, all_shifted: 0.0858179696854}
              16: {no_reference: 0.000583099326367, as_expected: 0.489115552311, displaced: 0.000921121567441, gone: 0.491878917014, all_shifted: 0.0175013097814}
              32: {no_reference: 0.00241924188599, as_expected: 0.48821694245, displaced: 0.000919429270151, gone: 0.490975230261, all_shifted: 0.0174691561329}
            all_shifted:
              1: {no_reference: 0.000184300542581, as_expected: 0.0157431454331, displaced: 6.17148604801e-05, gone: 0.0535543118487, all_shifted: 0.930456527315}
              2: {no_reference: 0.000148126203525, as_expected: 0.0595263418317, displaced: 4.94515259248e-05, gone: 0.00649285896024, all_shifted: 0.933783221479}
              4: {no_reference: 0.000286911114937, as_expected: 0.000831422460982, displaced: 0.000151167720179, gone: 0.048145952949, all_shifted: 0.950584545755}
              8: {no_reference: 0.000188444578449, as_expected: 0.0188284189184, displaced: 0.00619471430854, gone: 0.0189261293156, all_shifted: 0.955862292879}
              16: {no_reference: 0.000175951015237, as_expected: 0.000500768727356, displaced: 9.10488595192e-05, gone: 0.000591817586875, all_shifted: 0.998640413811}
              32: {no_reference: 0.000475330354596, as_expected: 0.00142134785122, displaced: 0.000258426882039, gone: 0.00167977473325, all_shifted: 0.996165120179}
          failure:
            no_reference:
              1: {no_reference: 0.996585008575, as_expected: 2.97660734374e-05, displaced: 5.20906285155e-05, gone: 0.00332569320499, all_shifted: 7.44151835936e-06}
              2: {no_reference: 0.998252547289, as_expected: 1.5231313709e-05, displaced: 0.00167510397049, gone: 5.33095979816e-05, all_shifted: 3.80782842725e-06}
              4: {no_reference: 0.975551852932, as_expected: 0.0119773499318, displaced: 0.000191896134933, gone: 0.0122514872674, all_shifted: 2.74137335619e-05}
              8: {no_reference: 0.974879549294, as_expected: 0.00335144837773, displaced: 0.00669904372381, gone: 0.0150661055732, all_shifted: 3.85303165272e-06}
              16: {no_reference: 0.991154414222, as_expected: 3.96742593274e-05, displaced: 0.00436328149989, gone: 0.00443271145371, all_shifted: 9.91856483185e-06}
              32: {no_reference: 0.998566915761, as_expected: 1.24911853037e-05, displaced: 2.18595742815e-05, gone: 0.00139561068322, all_shifted: 3.12279632592e-06}
            as_expected:
              1: {no_reference: 4.43060887721e-05, as_expected: 0.959519801506, displaced: 0.00683678327141, gone: 0.0332192878415, all_shifted: 0.000379821292856}
              2: {no_reference: 0.000214744163924, as_expected: 0.973833489158, displaced: 0.0135372434903, gone: 0.0122741831497, all_shifted: 0.00014034003784}
              4: {no_reference: 2.8004862279e-05, as_expected: 0.811209532139, displaced: 0.152302657408, gone: 0.0364376584978, all_shifted: 2.21470930097e-05}
              8: {no_reference: 0.000149853145068, as_expected: 0.852426272262, displaced: 0.120538618249, gone: 0.0268750883787, all_shifted: 1.01679650056e-05}
              16: {no_reference: 1.54721723042e-05, as_expected: 0.99919657069, displaced: 0.000506543874227, gone: 0.000253271937114, all_shifted: 2.8141326346e-05}
              32: {no_reference: 6.97659107707e-08, as_expected: 0.982972081275, displaced: 0.0109464743311, gone: 0.00547323716553, all_shifted: 0.000608137462837}
            displaced:
              1: {no_reference: 0.0187215382021, as_expected: 0.000192157723284, displaced: 0.94942943636, gone: 0.0315607888534, all_shifted: 9.60788616421e-05}
              2: {no_reference: 0.00581065759637, as_expected: 0.00484268663792, displaced: 0.918452984934, gone: 0.070832465592, all_shifted: 6.12052393065e-05}
              4: {no_reference: 0.00297015357867, as_expected: 5.20594272361e-05, displaced: 0.992416231018, gone: 0.0045355262624, all_shifted: 2.60297136181e-05}
              8: {no_reference: 0.00339816677845, as_expected: 3.15841172669e-05, displaced: 0.939005593442, gone: 0.0575488636032, all_shifted: 1.57920586335e-05}
              16: {no_reference: 0.000801068090788, as_expected: 0.000116731790849, displaced: 0.713255893683, gone: 0.28576794054, all_shifted: 5.83658954247e-05}
              32: {no_reference: 0.00349854227405, as_expected: 0.000588468612326, displaced: 0.989734068684, gone: 0.00588468612326, all_shifted: 0.000294234306163}
            gone:
              1: {no_reference: 0.00135385852665, as_expected: 0.0077816841852, displaced: 0.093514889868, gone: 0.897283455236, all_shifted: 6.61121839323e-05}
              2: {no_reference: 0.000430666809219, as_expected: 0.0892374688366, displaced: 0.0348529501809, gone: 0.875429211255, all_shifted: 4.97029186358e-05}
              4: {no_reference: 0.00666363294023, as_expected: 0.000265255300612, displaced: 0.0315753465793, gone: 0.961407346746, all_shifted: 8.84184335374e-05}
              8: {no_reference: 0.0006460475491, as_expected: 0.000186771019406, displaced: 0.00795048352693, gone: 0.991154440898, all_shifted: 6.22570064687e-05}
              16: {no_reference: 0.000583099326367, as_expected: 0.000137614707552, displaced: 0.000596330399393, gone: 0.998637083998, all_shifted: 4.5871569184e-05}
              32: {no_reference: 0.00241924188599, as_expected: 0.000622055072597, displaced: 0.00269557198126, gone: 0.994055779369, all_shifted: 0.000207351690866}
            all_shifted:
              1: {no_reference: 0.000184300542581, as_expected: 0.273802405678, displaced: 0.289094561314, gone: 0.436190534578, all_shifted: 0.000728197887442}
              2: {no_reference: 0.000148126203525, as_expected: 0.273812312125, displaced: 0.289105021047, gone: 0.43620631639, all_shifted: 0.000728224234375}
              4: {no_reference: 0.000286911114937, as_expected: 0.273774305478, displaced: 0.289064891688, gone: 0.436145768567, all_shifted: 0.000728123152866}
              8: {no_reference: 0.000188444578449, as_expected: 0.273801270822, displaced: 0.289093363075, gone: 0.436188726655, all_shifted: 0.000728194869207}
              16: {no_reference: 0.000175951015237, as_expected: 0.27380469222, displaced: 0.289096975562, gone: 0.436194177234, all_shifted: 0.000728203968671}
              32: {no_reference: 0.000475330354596, as_expected: 0.273722706327, displaced: 0.28901041067, gone: 0.436063566728, all_shifted: 0.000727985921082}
        detection:
          success: {effect: 0.00394996708361, pose: 0.565832784727, held: 0.0177748518762, grip: 0.00987491770902, still: 0.0362080315997, seen: 0.366359447005}
          failure: {effect: 0.00664451827243, pose: 0.00664451827243, held: 0.093023255814, grip: 0.00664451827243, still: 0.548172757475, seen: 0.338870431894}
      observe:
        onset: 0.000743417042092
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.378409804801, as_expected: 0.452371771824, displaced: 0.0168769951117, gone: 0.0220995278474, all_shifted: 0.130241900416}
          failure: {no_reference: 0.378409804801, as_expected: 0.133019382557, displaced: 0.151616217814, gone: 0.33695299466, all_shifted: 1.60016676682e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.999640527218, as_expected: 0.000274236967415, displaced: 7.41180993013e-06, gone: 7.41180993013e-05, all_shifted: 3.70590496506e-06}
              2: {no_reference: 0.994347363738, as_expected: 0.00431232044707, displaced: 0.000116549201272, gone: 0.00116549201272, all_shifted: 5.82746006361e-05}
              4: {no_reference: 0.993456322243, as_expected: 0.00654331601876, displaced: 3.14555060429e-08, gone: 3.14555060429e-07, all_shifted: 1.57277530215e-08}
              8: {no_reference: 0.958115363546, as_expected: 0.0418713367111, displaced: 1.62381161892e-08, gone: 1.32753860793e-05, all_shifted: 8.11905809462e-09}
              16: {no_reference: 0.99519680271, as_expected: 0.00467818212863, displaced: 9.66695632007e-09, gone: 0.000125000661415, all_shifted: 4.83347816003e-09}
              32: {no_reference: 0.999972598772, as_expected: 4.10275357948e-07, displaced: 8.9655668256e-06, gone: 1.80198418367e-05, all_shifted: 5.54426159389e-09}
            as_expected:
              1: {no_reference: 0.0084079998909, as_expected: 0.868590034819, displaced: 0.0671519267981, gone: 0.0557689678938, all_shifted: 8.10705981948e-05}
              2: {no_reference: 0.0108553806382, as_expected: 0.951750123233, displaced: 0.0116747172254, gone: 0.0140286173578, all_shifted: 0.0116911615455}
              4: {no_reference: 9.09154984587e-05, as_expected: 0.979565264142, displaced: 0.00330722904333, gone: 0.00711496552843, all_shifted: 0.00992162578782}
              8: {no_reference: 0.00211516966213, as_expected: 0.986650089039, displaced: 0.00372894929106, gone: 4.33680047001e-05, all_shifted: 0.00746242400275}
              16: {no_reference: 7.32463780274e-05, as_expected: 0.996891160244, displaced: 0.0015177256839, gone: 0.00151786178827, all_shifted: 5.90535497106e-09}
              32: {no_reference: 4.80844509588e-07, as_expected: 0.999854130663, displaced: 1.55473519024e-08, gone: 0.000145358104782, all_shifted: 1.48406540887e-08}
            displaced:
              1: {no_reference: 0.0548153145556, as_expected: 0.49072447112, displaced: 0.446258324258, gone: 0.000265623252014, all_shifted: 0.00793626681453}
              2: {no_reference: 0.00268184196756, as_expected: 0.133324131489, displaced: 0.862872110371, gone: 0.000373972057449, all_shifted: 0.000747944114898}
              4: {no_reference: 0.00148507678934, as_expected: 0.0581481701698, displaced: 0.939556773197, gone: 0.000269993281376, all_shifted: 0.000539986562752}
              8: {no_reference: 0.00193566462064, as_expected: 0.0528018743124, displaced: 0.944669663468, gone: 0.00019759919957, all_shifted: 0.000395198399139}
              16: {no_reference: 0.000200267022697, as_expected: 0.00646239015858, displaced: 0.992316965425, gone: 0.00034012579782, all_shifted: 0.00068025159564}
              32: {no_reference: 0.000713988219194, as_expected: 0.138587111123, displaced: 0.838816725217, gone: 0.00729405848015, all_shifted: 0.0145881169603}
            gone:
              1: {no_reference: 0.0035115705535, as_expected: 0.252298687793, displaced: 1.27386824516e-06, gone: 0.580618735385, all_shifted: 0.1635697324}
              2: {no_reference: 0.000293636460831, as_expected: 0.184491715235, displaced: 1.9290777304e-06, gone: 0.691834954853, all_shifted: 0.123377764374}
              4: {no_reference: 0.000693017825784, as_expected: 0.060752535126, displaced: 4.90581860819e-06, gone: 0.873761378639, all_shifted: 0.064788162591}
              8: {no_reference: 3.91543969151e-05, as_expected: 0.126828367177, displaced: 2.53364750997e-05, gone: 0.735931194135, all_shifted: 0.137175947816}
              16: {no_reference: 2.99025295573e-05, as_expected: 0.489386287333, displaced: 0.00092163142624, gone: 0.492151181612, all_shifted: 0.0175109970986}
              32: {no_reference: 0.000514732316168, as_expected: 0.489149011189, displaced: 0.00092118457851, gone: 0.491912564925, all_shifted: 0.0175025069917}
            all_shifted:
              1: {no_reference: 0.00010587477978, as_expected: 0.103480265715, displaced: 3.23276262331e-05, gone: 0.0280529480769, all_shifted: 0.868328583802}
              2: {no_reference: 5.21571139174e-05, as_expected: 0.0331900026647, displaced: 1.49857821838e-05, gone: 0.0322698947898, all_shifted: 0.934472959649}
              4: {no_reference: 2.58478481925e-05, as_expected: 3.92175576629e-05, displaced: 7.13046502962e-06, gone: 0.0494402379993, all_shifted: 0.95048756613}
              8: {no_reference: 1.11505667722e-05, as_expected: 0.018866618108, displaced: 0.00628639023649, gone: 0.0188695970674, all_shifted: 0.955966244021}
              16: {no_reference: 9.7210505656e-06, as_expected: 1.42263171163e-05, displaced: 2.58660311205e-06, gone: 1.68129202283e-05, all_shifted: 0.999956653109}
              32: {no_reference: 7.09448290442e-05, as_expected: 0.000114621088453, displaced: 2.08401979006e-05, gone: 0.000135461286354, all_shifted: 0.999658132598}
          failure:
            no_reference:
              1: {no_reference: 0.999640527218, as_expected: 3.13327088815e-06, displaced: 5.48322405427e-06, gone: 0.000350072968947, all_shifted: 7.83317722038e-07}
              2: {no_reference: 0.994347363738, as_expected: 4.26756695206e-07, displaced: 0.0056506091674, gone: 1.49364843322e-06, all_shifted: 1.06689173801e-07}
              4: {no_reference: 0.993456322243, as_expected: 0.00618009766565, displaced: 5.59463950242e-06, gone: 0.00035718621771, all_shifted: 7.99234214632e-07}
              8: {no_reference: 0.958115363546, as_expected: 0.00324453740226, displaced: 0.012871141271, gone: 0.0257688963047, all_shifted: 6.14763524385e-08}
              16: {no_reference: 0.99519680271, as_expected: 4.66100898559e-07, displaced: 0.00240089949389, gone: 0.00240171517046, all_shifted: 1.1652522464e-07}
              32: {no_reference: 0.999972598772, as_expected: 2.388371951e-07, displaced: 4.17965091425e-07, gone: 2.66847166964e-05, all_shifted: 5.97092987749e-08}
            as_expected:
              1: {no_reference: 0.0084079998909, as_expected: 0.909545890612, displaced: 0.00338795917634, gone: 0.078469930366, all_shifted: 0.000188219954241}
              2: {no_reference: 0.0108553806382, as_expected: 0.977887312632, displaced: 0.00587215907632, gone: 0.00532427122544, all_shifted: 6.08764278758e-05}
              4: {no_reference: 9.09154984587e-05, as_expected: 0.989433677323, displaced: 0.00921317620721, gone: 0.00124796207499, all_shifted: 1.42688961612e-05}
              8: {no_reference: 0.00211516966213, as_expected: 0.990693047226, displaced: 0.00443099152535, gone: 0.00275392909392, all_shifted: 6.86249307995e-06}
              16: {no_reference: 7.32463780274e-05, as_expected: 0.999616962863, displaced: 0.000199151201983, gone: 9.95756009917e-05, all_shifted: 1.10639556657e-05}
              32: {no_reference: 4.80844509588e-07, as_expected: 0.995945315184, displaced: 0.00260627398195, gone: 0.00130313699097, all_shifted: 0.000144792998997}
            displaced:
              1: {no_reference: 0.0548153145556, as_expected: 0.000125641038304, displaced: 0.837622600681, gone: 0.107373623206, all_shifted: 6.28205191522e-05}
              2: {no_reference: 0.00268184196756, as_expected: 0.0329308579252, displaced: 0.895379021771, gone: 0.0689748476889, all_shifted: 3.34306472004e-05}
              4: {no_reference: 0.00148507678934, as_expected: 3.2847786149e-05, displaced: 0.952142485262, gone: 0.0463231662695, all_shifted: 1.64238930745e-05}
              8: {no_reference: 0.00193566462064, as_expected: 2.25808346573e-05, displaced: 0.939039378669, gone: 0.0589910854586, all_shifted: 1.12904173286e-05}
              16: {no_reference: 0.000200267022697, as_expected: 2.73642693429e-05, displaced: 0.995264264428, gone: 0.00449442214497, all_shifted: 1.36821346714e-05}
              32: {no_reference: 0.000713988219194, as_expected: 6.6850264903e-05, displaced: 0.998517233734, gone: 0.00066850264903, all_shifted: 3.34251324515e-05}
            gone:
              1: {no_reference: 0.0035115705535, as_expected: 0.0333426038228, displaced: 0.0365663721364, gone: 0.926553602174, all_shifted: 2.58513133452e-05}
              2: {no_reference: 0.000293636460831, as_expected: 0.00127551705035, displaced: 0.0621411696474, gone: 0.936278840213, all_shifted: 1.08366281431e-05}
              4: {no_reference: 0.000693017825784, as_expected: 1.42291010892e-05, displaced: 0.0231942839496, gone: 0.97609372609, all_shifted: 4.74303369641e-06}
              8: {no_reference: 3.91543969151e-05, as_expected: 6.67028627935e-06, displaced: 0.00742668354792, gone: 0.99252526834, all_shifted: 2.22342875978e-06}
              16: {no_reference: 2.99025295573e-05, as_expected: 3.62138695138e-06, displaced: 1.56926767893e-05, gone: 0.999949576278, all_shifted: 1.20712898379e-06}
              32: {no_reference: 0.000514732316168, as_expected: 7.40373803668e-05, displaced: 0.000320828648256, gone: 0.999065722528, all_shifted: 2.46791267889e-05}
            all_shifted:
              1: {no_reference: 0.00010587477978, as_expected: 0.273823882799, displaced: 0.289117237955, gone: 0.436224749459, all_shifted: 0.000728255007444}
              2: {no_reference: 5.21571139174e-05, as_expected: 0.273838593536, displaced: 0.289132770303, gone: 0.436248184915, all_shifted: 0.000728294131745}
              4: {no_reference: 2.58478481925e-05, as_expected: 0.273845798404, displaced: 0.28914037757, gone: 0.436259662883, all_shifted: 0.000728313293628}
              8: {no_reference: 1.11505667722e-05, as_expected: 0.273849823297, displaced: 0.289144627258, gone: 0.43626607488, all_shifted: 0.000728323998131}
              16: {no_reference: 9.7210505656e-06, as_expected: 0.273850214774, displaced: 0.289145040599, gone: 0.436266698537, all_shifted: 0.000728325039293}
              32: {no_reference: 7.09448290442e-05, as_expected: 0.273833448466, displaced: 0.289127337875, gone: 0.436239988381, all_shifted: 0.000728280448049}
      pick-up:
        onset: 0.089274868238
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.546365249268, as_expected: 0.450885603307, displaced: 0.0022471577325, gone: 0.000494326615521, all_shifted: 7.66307737662e-06}
          failure: {no_reference: 0.546365249268, as_expected: 0.256139271028, displaced: 0.121463150548, gone: 0.0760236104195, all_shifted: 8.71873639243e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.993616358554, as_expected: 0.0048699945052, displaced: 0.000131621473114, gone: 0.00131621473114, all_shifted: 6.58107365568e-05}
              2: {no_reference: 0.99994381181, as_expected: 4.28652171529e-05, displaced: 1.15851938251e-06, gone: 1.15851938251e-05, all_shifted: 5.79259691255e-07}
              4: {no_reference: 0.999598552593, as_expected: 0.000401243669022, displaced: 1.77163194955e-08, gone: 1.77163194955e-07, all_shifted: 8.85815974773e-09}
              8: {no_reference: 0.999791011225, as_expected: 0.000203110666551, displaced: 7.17678526441e-09, gone: 5.86734286682e-06, all_shifted: 3.58839263221e-09}
              16: {no_reference: 0.999960493141, as_expected: 1.52293868365e-05, displaced: 1.87728641512e-09, gone: 2.42746564467e-05, all_shifted: 9.3864320756e-10}
              32: {no_reference: 0.998300452649, as_expected: 6.06349573266e-08, displaced: 0.000566490928702, gone: 0.00113299496767, all_shifted: 8.19391315224e-10}
            as_expected:
              1: {no_reference: 7.68494991092e-05, as_expected: 0.995834230416, displaced: 0.000192856385231, gone: 0.00385741912586, all_shifted: 3.86445739049e-05}
              2: {no_reference: 0.000314795422115, as_expected: 0.998689553721, displaced: 1.32976465638e-05, gone: 0.000962424971014, all_shifted: 1.99282394891e-05}
              4: {no_reference: 3.7328834073e-05, as_expected: 0.999735974688, displaced: 6.67051956622e-06, gone: 0.000200037281488, all_shifted: 1.99886772217e-05}
              8: {no_reference: 0.0838072907317, as_expected: 0.916166076974, displaced: 1.9685644296e-06, gone: 1.87681572753e-05, all_shifted: 5.89557280486e-06}
              16: {no_reference: 0.0242679029992, as_expected: 0.97572718552, displaced: 2.42078051245e-06, gone: 2.48779304557e-06, all_shifted: 2.90756858559e-09}
              32: {no_reference: 9.30363643959e-08, as_expected: 0.997359301051, displaced: 2.80462083613e-09, gone: 0.0026406004304, all_shifted: 2.67713807085e-09}
            displaced:
              1: {no_reference: 0.0705936920223, as_expected: 0.311452827718, displaced: 0.594456705237, gone: 0.000760957504014, all_shifted: 0.0227358175182}
              2: {no_reference: 0.0517934446506, as_expected: 0.063448611528, displaced: 0.882211709294, gone: 0.00084874484234, all_shifted: 0.00169748968468}
              4: {no_reference: 0.042345585449, as_expected: 0.0297715243614, displaced: 0.925977630786, gone: 0.000635086467836, all_shifted: 0.00127017293567}
              8: {no_reference: 0.0978598865923, as_expected: 0.0148514557791, displaced: 0.8863382234, gone: 0.000316811409401, all_shifted: 0.000633622818801}
              16: {no_reference: 0.00084322956925, as_expected: 0.00738136735343, displaced: 0.990609924022, gone: 0.000388493018602, all_shifted: 0.000776986037203}
              32: {no_reference: 0.00349854227405, as_expected: 0.138200932093, displaced: 0.836479325828, gone: 0.00727373326807, all_shifted: 0.0145474665361}
            gone:
              1: {no_reference: 0.192033659792, as_expected: 0.620033657713, displaced: 3.58958423256e-06, gone: 0.181557702579, all_shifted: 0.00637139033196}
              2: {no_reference: 0.0603435299149, as_expected: 0.393347515232, displaced: 1.19934441871e-05, gone: 0.532906535072, all_shifted: 0.0133904263365}
              4: {no_reference: 0.122742778131, as_expected: 0.343845016732, displaced: 2.77657759947e-05, gone: 0.520667949258, all_shifted: 0.0127164901024}
              8: {no_reference: 0.0006460475491, as_expected: 0.234084725932, displaced: 0.000126670966656, gone: 0.679324585867, all_shifted: 0.0858179696854}
              16: {no_reference: 0.000583099326367, as_expected: 0.489115552311, displaced: 0.000921121567441, gone: 0.491878917014, all_shifted: 0.0175013097814}
              32: {no_reference: 0.00241924188599, as_expected: 0.48821694245, displaced: 0.000919429270151, gone: 0.490975230261, all_shifted: 0.0174691561329}
            all_shifted:
              1: {no_reference: 0.000497611464968, as_expected: 0.0692747733145, displaced: 0.000271564725616, gone: 0.0356557543783, all_shifted: 0.894300296117}
              2: {no_reference: 0.000370315508814, as_expected: 0.0381185954028, displaced: 0.000197817092927, gone: 0.0259728786985, all_shifted: 0.935340393297}
              4: {no_reference: 0.000286911114937, as_expected: 0.000831422460982, displaced: 0.000151167720179, gone: 0.048145952949, all_shifted: 0.950584545755}
              8: {no_reference: 0.000188444578449, as_expected: 0.0188284189184, displaced: 0.00619471430854, gone: 0.0189261293156, all_shifted: 0.955862292879}
              16: {no_reference: 0.000175951015237, as_expected: 0.000500768727356, displaced: 9.10488595192e-05, gone: 0.000591817586875, all_shifted: 0.998640413811}
              32: {no_reference: 0.000475330354596, as_expected: 0.00142134785122, displaced: 0.000258426882039, gone: 0.00167977473325, all_shifted: 0.996165120179}
          failure:
            no_reference:
              1: {no_reference: 0.993616358554, as_expected: 9.34129479586e-07, displaced: 1.63472658928e-06, gone: 0.00638083905757, all_shifted: 2.33532369897e-07}
              2: {no_reference: 0.99994381181, as_expected: 4.89752852379e-07, displaced: 5.38618640028e-05, gone: 1.71413498333e-06, all_shifted: 1.22438213095e-07}
              4: {no_reference: 0.999598552593, as_expected: 0.000196672412674, displaced: 3.15100385769e-06, gone: 0.000201173846756, all_shifted: 4.50143408241e-07}
              8: {no_reference: 0.999791011225, as_expected: 2.78822660377e-05, displaced: 5.57324769036e-05, gone: 0.000125341976482, all_shifted: 3.20551718196e-08}
              16: {no_reference: 0.999960493141, as_expected: 1.77196334647e-07, displaced: 1.94876351045e-05, gone: 1.97977286901e-05, all_shifted: 4.42990836618e-08}
              32: {no_reference: 0.998300452649, as_expected: 1.05391629038e-07, displaced: 1.84435350817e-07, gone: 0.00169923117583, all_shifted: 2.63479072596e-08}
            as_expected:
              1: {no_reference: 7.68494991092e-05, as_expected: 0.945990846237, displaced: 0.00911871739793, gone: 0.0443069914551, all_shifted: 0.000506595410996}
              2: {no_reference: 0.000314795422115, as_expected: 0.907563142182, displaced: 0.0823819941218, gone: 0.00962996162481, all_shifted: 0.000110106649244}
              4: {no_reference: 3.7328834073e-05, as_expected: 0.872158938407, displaced: 0.126180613843, gone: 0.00160477035996, all_shifted: 1.83485556875e-05}
              8: {no_reference: 0.0838072907317, as_expected: 0.750969628429, displaced: 0.0584514952458, gone: 0.10676019, all_shifted: 1.13955932085e-05}
              16: {no_reference: 0.0242679029992, as_expected: 0.974760639917, displaced: 0.000624508125222, gone: 0.000312254062611, all_shifted: 3.46948958457e-05}
              32: {no_reference: 9.30363643959e-08, as_expected: 0.9829720584, displaced: 0.0109464740763, gone: 0.00547323703816, all_shifted: 0.000608137448685}
            displaced:
              1: {no_reference: 0.0705936920223, as_expected: 0.000228294376391, displaced: 0.812764947937, gone: 0.116298918476, all_shifted: 0.000114147188196}
              2: {no_reference: 0.0517934446506, as_expected: 0.00640470946478, displaced: 0.92137350995, gone: 0.0203473887655, all_shifted: 8.0947169369e-05}
              4: {no_reference: 0.042345585449, as_expected: 9.07598867554e-05, displaced: 0.949611083424, gone: 0.00790719129668, all_shifted: 4.53799433777e-05}
              8: {no_reference: 0.0978598865923, as_expected: 0.000164862479955, displaced: 0.862100576343, gone: 0.039792243345, all_shifted: 8.24312399775e-05}
              16: {no_reference: 0.00084322956925, as_expected: 0.000350555220825, displaced: 0.941054280691, gone: 0.0575766569088, all_shifted: 0.000175277610413}
              32: {no_reference: 0.00349854227405, as_expected: 0.000588468612326, displaced: 0.989734068684, gone: 0.00588468612326, all_shifted: 0.000294234306163}
            gone:
              1: {no_reference: 0.192033659792, as_expected: 0.00912940215079, displaced: 0.0188017398537, gone: 0.779957635982, all_shifted: 7.75622217273e-05}
              2: {no_reference: 0.0603435299149, as_expected: 0.00600013872407, displaced: 0.0357459503256, gone: 0.897859404632, all_shifted: 5.09764037583e-05}
              4: {no_reference: 0.122742778131, as_expected: 0.000116619533862, displaced: 0.101989452948, gone: 0.77511227621, all_shifted: 3.88731779541e-05}
              8: {no_reference: 0.0006460475491, as_expected: 0.000186771019406, displaced: 0.00795048352693, gone: 0.991154440898, all_shifted: 6.22570064687e-05}
              16: {no_reference: 0.000583099326367, as_expected: 0.000137614707552, displaced: 0.000596330399393, gone: 0.998637083998, all_shifted: 4.5871569184e-05}
              32: {no_reference: 0.00241924188599, as_expected: 0.000622055072597, displaced: 0.00269557198126, gone: 0.994055779369, all_shifted: 0.000207351690866}
            all_shifted:
              1: {no_reference: 0.000497611464968, as_expected: 0.273716604581, displaced: 0.289003968134, gone: 0.436053846127, all_shifted: 0.000727969693034}
              2: {no_reference: 0.000370315508814, as_expected: 0.273751464944, displaced: 0.289040775487, gone: 0.436109381653, all_shifted: 0.000728062406767}
              4: {no_reference: 0.000286911114937, as_expected: 0.273774305478, displaced: 0.289064891688, gone: 0.436145768567, all_shifted: 0.000728123152866}
              8: {no_reference: 0.000188444578449, as_expected: 0.273801270822, displaced: 0.289093363075, gone: 0.436188726655, all_shifted: 0.000728194869207}
              16: {no_reference: 0.000175951015237, as_expected: 0.27380469222, displaced: 0.289096975562, gone: 0.436194177234, all_shifted: 0.000728203968671}
              32: {no_reference: 0.000475330354596, as_expected: 0.273722706327, displaced: 0.28901041067, gone: 0.436063566728, all_shifted: 0.000727985921082}
        detection:
          success: {effect: 0.0389030612245, pose: 0.0650510204082, held: 0.50318877551, grip: 0.206632653061, still: 0.0389030612245, seen: 0.147321428571}
          failure: {effect: 0.00581395348837, pose: 0.00581395348837, held: 0.623062015504, grip: 0.00581395348837, still: 0.312984496124, seen: 0.046511627907}
      stack:
        onset: 0.0378636805236
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.158121071226, as_expected: 0.720573340599, displaced: 0.00432359465686, gone: 0.116968231796, all_shifted: 1.37617221924e-05}
          failure: {no_reference: 0.158121071226, as_expected: 0.118164972311, displaced: 0.455590452348, gone: 0.268072338673, all_shifted: 5.11654412451e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.999624726217, as_expected: 0.000286291339609, displaced: 7.73760377321e-06, gone: 7.73760377321e-05, all_shifted: 3.8688018866e-06}
              2: {no_reference: 0.999897208664, as_expected: 7.84181325561e-05, displaced: 2.119408988e-06, gone: 2.119408988e-05, all_shifted: 1.059704494e-06}
              4: {no_reference: 0.905851728431, as_expected: 0.0941480562187, displaced: 1.87261106684e-08, gone: 1.87261106684e-07, all_shifted: 9.36305533418e-09}
              8: {no_reference: 0.900543049244, as_expected: 0.0954845760604, displaced: 1.70735206275e-08, gone: 0.00397234908501, all_shifted: 8.53676031376e-09}
              16: {no_reference: 0.920856606127, as_expected: 0.0284951840494, displaced: 6.64143088809e-09, gone: 0.0506481998615, all_shifted: 3.32071544405e-09}
              32: {no_reference: 0.998566915761, as_expected: 2.14574012205e-05, displaced: 0.000468899144976, gone: 0.000942437728053, all_shifted: 2.89964881359e-07}
            as_expected:
              1: {no_reference: 0.00207203255967, as_expected: 0.688854241832, displaced: 0.00627310010799, gone: 0.302783095212, all_shifted: 1.75302884481e-05}
              2: {no_reference: 0.0413926833376, as_expected: 0.744386275479, displaced: 1.02487791305e-05, gone: 0.214195433286, all_shifted: 1.5359118172e-05}
              4: {no_reference: 0.0160993395882, as_expected: 0.872044349773, displaced: 0.00180855283003, gone: 0.110018453874, all_shifted: 2.93039350854e-05}
              8: {no_reference: 0.0144891981377, as_expected: 0.958761910676, displaced: 4.34640143185e-06, gone: 0.0267315279255, all_shifted: 1.30168592378e-05}
              16: {no_reference: 6.74539348671e-05, as_expected: 0.992222157566, displaced: 0.00385513400009, gone: 0.00385524948785, all_shifted: 5.01083259841e-09}
              32: {no_reference: 6.98683069216e-08, as_expected: 0.978891482004, displaced: 2.10449726763e-09, gone: 0.0211084440147, all_shifted: 2.00883830092e-09}
            displaced:
              1: {no_reference: 0.0196130400212, as_expected: 0.688009068692, displaced: 0.278099926797, gone: 0.000462400657542, all_shifted: 0.013815563832}
              2: {no_reference: 0.00871598639456, as_expected: 0.0759023240952, displaced: 0.912335679304, gone: 0.00101533673545, all_shifted: 0.00203067347089}
              4: {no_reference: 0.00561029009305, as_expected: 0.0309135498395, displaced: 0.961497815566, gone: 0.000659448167232, all_shifted: 0.00131889633446}
              8: {no_reference: 0.00588144250116, as_expected: 0.0163656482806, displaced: 0.976705572679, gone: 0.000349112179618, all_shifted: 0.000698224359236}
              16: {no_reference: 0.000890075656431, as_expected: 0.00794914222028, displaced: 0.989905654404, gone: 0.00041837590633, all_shifted: 0.000836751812661}
              32: {no_reference: 0.00349854227405, as_expected: 0.138200932093, displaced: 0.836479325828, gone: 0.00727373326807, all_shifted: 0.0145474665361}
            gone:
              1: {no_reference: 0.0251840899395, as_expected: 0.509831600486, displaced: 9.9746711368e-08, gone: 0.464807162796, all_shifted: 0.000177047031434}
              2: {no_reference: 8.72973261931e-05, as_expected: 0.42336548873, displaced: 2.22554723749e-07, gone: 0.576298513755, all_shifted: 0.000248477633923}
              4: {no_reference: 0.000727959901034, as_expected: 0.46424880847, displaced: 1.37568255012e-06, gone: 0.534391804996, all_shifted: 0.000630050949627}
              8: {no_reference: 0.000307641690047, as_expected: 0.323117296093, displaced: 3.95804900827e-05, gone: 0.649720202838, all_shifted: 0.0268152788892}
              16: {no_reference: 0.000583099326367, as_expected: 0.489115552311, displaced: 0.000921121567441, gone: 0.491878917014, all_shifted: 0.0175013097814}
              32: {no_reference: 0.00241924188599, as_expected: 0.48821694245, displaced: 0.000919429270151, gone: 0.490975230261, all_shifted: 0.0174691561329}
            all_shifted:
              1: {no_reference: 0.000497611464968, as_expected: 0.0692747733145, displaced: 0.000271564725616, gone: 0.0356557543783, all_shifted: 0.894300296117}
              2: {no_reference: 0.000370315508814, as_expected: 0.0381185954028, displaced: 0.000197817092927, gone: 0.0259728786985, all_shifted: 0.935340393297}
              4: {no_reference: 0.000286911114937, as_expected: 0.000831422460982, displaced: 0.000151167720179, gone: 0.048145952949, all_shifted: 0.950584545755}
              8: {no_reference: 0.000188444578449, as_expected: 0.0188284189184, displaced: 0.00619471430854, gone: 0.0189261293156, all_shifted: 0.955862292879}
              16: {no_reference: 0.000175951015237, as_expected: 0.000500768727356, displaced: 9.10488595192e-05, gone: 0.000591817586875, all_shifted: 0.998640413811}
              32: {no_reference: 0.000475330354596, as_expected: 0.00142134785122, displaced: 0.000258426882039, gone: 0.00167977473325, all_shifted: 0.996165120179}
          failure:
            no_reference:
              1: {no_reference: 0.999624726217, as_expected: 3.27099708104e-06, displaced: 5.72424489182e-06, gone: 0.000365460791757, all_shifted: 8.17749270259e-07}
              2: {no_reference: 0.999897208664, as_expected: 8.95959629943e-07, displaced: 9.8535527676e-05, gone: 3.1358587048e-06, all_shifted: 2.23989907486e-07}
              4: {no_reference: 0.905851728431, as_expected: 0.00502408600289, displaced: 8.04938230087e-05, gone: 0.0890321926255, all_shifted: 1.14991175727e-05}
              8: {no_reference: 0.900543049244, as_expected: 0.0475740815428, displaced: 0.00156724161504, gone: 0.050314726181, all_shifted: 9.01416948321e-07}
              16: {no_reference: 0.920856606127, as_expected: 0.000354974290167, displaced: 0.0390392355013, gone: 0.0396604405091, all_shifted: 8.87435725417e-05}
              32: {no_reference: 0.998566915761, as_expected: 1.24911853037e-05, displaced: 2.18595742815e-05, gone: 0.00139561068322, all_shifted: 3.12279632592e-06}
            as_expected:
              1: {no_reference: 0.00207203255967, as_expected: 0.944103276266, displaced: 0.00910052248917, gone: 0.0442185841022, all_shifted: 0.000505584582732}
              2: {no_reference: 0.0413926833376, as_expected: 0.751112994118, displaced: 0.0239224008613, gone: 0.183323919152, all_shifted: 0.000248002530537}
              4: {no_reference: 0.0160993395882, as_expected: 0.890868906509, displaced: 0.0818219212845, gone: 0.0110831110107, all_shifted: 0.00012672160743}
              8: {no_reference: 0.0144891981377, as_expected: 0.82234315715, displaced: 0.143214252171, gone: 0.0199037944406, all_shifted: 4.95981003705e-05}
              16: {no_reference: 6.74539348671e-05, as_expected: 0.996134630366, displaced: 0.00244151723544, gone: 0.00122075861772, all_shifted: 0.000135639846413}
              32: {no_reference: 6.98683069216e-08, as_expected: 0.982972081174, displaced: 0.0109464743299, gone: 0.00547323716497, all_shifted: 0.000608137462774}
            displaced:
              1: {no_reference: 0.0196130400212, as_expected: 0.00032296911518, displaced: 0.815373885889, gone: 0.164528620417, all_shifted: 0.00016148455759}
              2: {no_reference: 0.00871598639456, as_expected: 0.00969477099543, displaced: 0.950666990821, gone: 0.0307997225356, all_shifted: 0.000122529253524}
              4: {no_reference: 0.00561029009305, as_expected: 0.000167953823477, displaced: 0.979505290539, gone: 0.0146324886326, all_shifted: 8.39769117387e-05}
              8: {no_reference: 0.00588144250116, as_expected: 9.73268720565e-05, displaced: 0.893558065306, gone: 0.100414501885, all_shifted: 4.86634360283e-05}
              16: {no_reference: 0.000890075656431, as_expected: 0.000350538784825, displaced: 0.941010158775, gone: 0.0575739573914, all_shifted: 0.000175269392413}
              32: {no_reference: 0.00349854227405, as_expected: 0.000588468612326, displaced: 0.989734068684, gone: 0.00588468612326, all_shifted: 0.000294234306163}
            gone:
              1: {no_reference: 0.0251840899395, as_expected: 0.00990068941463, displaced: 0.0203901836803, gone: 0.944440921987, all_shifted: 8.4114978719e-05}
              2: {no_reference: 8.72973261931e-05, as_expected: 0.00702421872698, displaced: 0.342208806563, gone: 0.650620000528, all_shifted: 5.96768552162e-05}
              4: {no_reference: 0.000727959901034, as_expected: 0.000266840331412, displaced: 0.0317640247951, gone: 0.967152228195, all_shifted: 8.89467771373e-05}
              8: {no_reference: 0.000307641690047, as_expected: 0.000186834264673, displaced: 0.00795317575645, gone: 0.991490070201, all_shifted: 6.22780882243e-05}
              16: {no_reference: 0.000583099326367, as_expected: 0.000137614707552, displaced: 0.000596330399393, gone: 0.998637083998, all_shifted: 4.5871569184e-05}
              32: {no_reference: 0.00241924188599, as_expected: 0.000622055072597, displaced: 0.00269557198126, gone: 0.994055779369, all_shifted: 0.000207351690866}
            all_shifted:
              1: {no_reference: 0.000497611464968, as_expected: 0.273716604581, displaced: 0.289003968134, gone: 0.436053846127, all_shifted: 0.000727969693034}
              2: {no_reference: 0.000370315508814, as_expected: 0.273751464944, displaced: 0.289040775487, gone: 0.436109381653, all_shifted: 0.000728062406767}
              4: {no_reference: 0.000286911114937, as_expected: 0.273774305478, displaced: 0.289064891688, gone: 0.436145768567, all_shifted: 0.000728123152866}
              8: {no_reference: 0.000188444578449, as_expected: 0.273801270822, displaced: 0.289093363075, gone: 0.436188726655, all_shifted: 0.000728194869207}
              16: {no_reference: 0.000175951015237, as_expected: 0.27380469222, displaced: 0.289096975562, gone: 0.436194177234, all_shifted: 0.000728203968671}
              32: {no_reference: 0.000475330354596, as_expected: 0.273722706327, displaced: 0.28901041067, gone: 0.436063566728, all_shifted: 0.000727985921082}
        detection:
          success: {effect: 0.140306122449, pose: 0.130102040816, held: 0.19387755102, grip: 0.225765306122, still: 0.015306122449, seen: 0.294642857143}
          failure: {effect: 0.0139534883721, pose: 0.0139534883721, held: 0.195348837209, grip: 0.0139534883721, still: 0.551162790698, seen: 0.211627906977}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        no_reference:
          1: {no_reference: 0.996585008575, as_expected: 0.00260525119044, displaced: 7.04121943362e-05, gone: 0.000704121943362, all_shifted: 3.52060971681e-05}
          2: {no_reference: 0.998252547289, as_expected: 0.00133310825345, displaced: 3.6029952796e-05, gone: 0.00036029952796, all_shifted: 1.8014976398e-05}
          4: {no_reference: 0.975551852932, as_expected: 0.0244357394434, displaced: 1.07892385727e-06, gone: 1.07892385727e-05, all_shifted: 5.39461928636e-07}
          8: {no_reference: 0.974879549294, as_expected: 0.0244139021194, displaced: 8.62649588782e-07, gone: 0.000705254612591, all_shifted: 4.31324794391e-07}
          16: {no_reference: 0.991154414222, as_expected: 0.00340985971269, displaced: 4.20324428346e-07, gone: 0.00543509557843, all_shifted: 2.10162214173e-07}
          32: {no_reference: 0.998566915761, as_expected: 2.14574012205e-05, displaced: 0.000468899144976, gone: 0.000942437728053, all_shifted: 2.89964881359e-07}
        as_expected:
          1: {no_reference: 0.00173679867987, as_expected: 0.81834399251, displaced: 0.00848599814214, gone: 0.169732785857, all_shifted: 0.00170042481077}
          2: {no_reference: 0.0138509985731, as_expected: 0.901306631174, displaced: 0.00113313200632, gone: 0.0820110937003, all_shifted: 0.00169814454659}
          4: {no_reference: 0.00317295089621, as_expected: 0.95987486306, displaced: 0.00108731411223, gone: 0.0326066593426, all_shifted: 0.00325821258932}
          8: {no_reference: 0.0273332136604, as_expected: 0.966057417193, displaced: 0.000488541045537, gone: 0.00465771657771, all_shifted: 0.00146311152372}
          16: {no_reference: 0.00528838849358, as_expected: 0.993392825248, displaced: 0.000650005974164, gone: 0.000667999570297, all_shifted: 7.80713881827e-07}
          32: {no_reference: 1.42810819348e-05, as_expected: 0.991960272333, displaced: 8.58214015648e-07, gone: 0.0080237691663, all_shifted: 8.19204287664e-07}
        displaced:
          1: {no_reference: 0.0411873840445, as_expected: 0.455350935265, displaced: 0.469108874969, gone: 0.00111253673209, all_shifted: 0.0332402689895}
          2: {no_reference: 0.0139455782313, as_expected: 0.106129777633, displaced: 0.875665586331, gone: 0.00141968593505, all_shifted: 0.00283937187009}
          4: {no_reference: 0.0100985221675, as_expected: 0.0556443897111, displaced: 0.930696068018, gone: 0.00118700670102, all_shifted: 0.00237401340203}
          8: {no_reference: 0.015291750503, as_expected: 0.0425506855295, displaced: 0.939434488966, gone: 0.000907691667007, all_shifted: 0.00181538333401}
          16: {no_reference: 0.00160213618158, as_expected: 0.0206734350857, displaced: 0.97446020214, gone: 0.00108807553082, all_shifted: 0.00217615106165}
          32: {no_reference: 0.00349854227405, as_expected: 0.138200932093, displaced: 0.836479325828, gone: 0.00727373326807, all_shifted: 0.0145474665361}
        gone:
          1: {no_reference: 0.0224740515424, as_expected: 0.564074046968, displaced: 7.89708531162e-06, gone: 0.399426945674, all_shifted: 0.0140170587303}
          2: {no_reference: 0.00258400085532, as_expected: 0.417526103855, displaced: 1.273066647e-05, gone: 0.565663645227, all_shifted: 0.0142135193962}
          4: {no_reference: 0.0086627228223, as_expected: 0.3885592209, displaced: 3.13764858096e-05, gone: 0.588376515193, all_shifted: 0.0143701645984}
          8: {no_reference: 0.0006460475491, as_expected: 0.234084725932, displaced: 0.000126670966656, gone: 0.679324585867, all_shifted: 0.0858179696854}
          16: {no_reference: 0.000583099326367, as_expected: 0.489115552311, displaced: 0.000921121567441, gone: 0.491878917014, all_shifted: 0.0175013097814}
          32: {no_reference: 0.00241924188599, as_expected: 0.48821694245, displaced: 0.000919429270151, gone: 0.490975230261, all_shifted: 0.0174691561329}
        all_shifted:
          1: {no_reference: 0.000497611464968, as_expected: 0.0692747733145, displaced: 0.000271564725616, gone: 0.0356557543783, all_shifted: 0.894300296117}
          2: {no_reference: 0.000370315508814, as_expected: 0.0381185954028, displaced: 0.000197817092927, gone: 0.0259728786985, all_shifted: 0.935340393297}
          4: {no_reference: 0.000286911114937, as_expected: 0.000831422460982, displaced: 0.000151167720179, gone: 0.048145952949, all_shifted: 0.950584545755}
          8: {no_reference: 0.000188444578449, as_expected: 0.0188284189184, displaced: 0.00619471430854, gone: 0.0189261293156, all_shifted: 0.955862292879}
          16: {no_reference: 0.000175951015237, as_expected: 0.000500768727356, displaced: 9.10488595192e-05, gone: 0.000591817586875, all_shifted: 0.998640413811}
          32: {no_reference: 0.000475330354596, as_expected: 0.00142134785122, displaced: 0.000258426882039, gone: 0.00167977473325, all_shifted: 0.996165120179}
      failure:
        no_reference:
          1: {no_reference: 0.996585008575, as_expected: 2.97660734374e-05, displaced: 5.20906285155e-05, gone: 0.00332569320499, all_shifted: 7.44151835936e-06}
          2: {no_reference: 0.998252547289, as_expected: 1.5231313709e-05, displaced: 0.00167510397049, gone: 5.33095979816e-05, all_shifted: 3.80782842725e-06}
          4: {no_reference: 0.975551852932, as_expected: 0.0119773499318, displaced: 0.000191896134933, gone: 0.0122514872674, all_shifted: 2.74137335619e-05}
          8: {no_reference: 0.974879549294, as_expected: 0.00335144837773, displaced: 0.00669904372381, gone: 0.0150661055732, all_shifted: 3.85303165272e-06}
          16: {no_reference: 0.991154414222, as_expected: 3.96742593274e-05, displaced: 0.00436328149989, gone: 0.00443271145371, all_shifted: 9.91856483185e-06}
          32: {no_reference: 0.998566915761, as_expected: 1.24911853037e-05, displaced: 2.18595742815e-05, gone: 0.00139561068322, all_shifted: 3.12279632592e-06}
        as_expected:
          1: {no_reference: 0.00173679867987, as_expected: 0.93363313897, displaced: 0.0109274632713, gone: 0.0530955177858, all_shifted: 0.000607081292848}
          2: {no_reference: 0.0138509985731, as_expected: 0.929402386614, displaced: 0.0296007879349, gone: 0.0268389567455, all_shifted: 0.000306870132154}
          4: {no_reference: 0.00317295089621, as_expected: 0.902573053302, displaced: 0.0828968895212, gone: 0.0112287198172, all_shifted: 0.000128386463263}
          8: {no_reference: 0.0273332136604, as_expected: 0.879172423985, displaced: 0.0576036180167, gone: 0.0358015308004, all_shifted: 8.92135378183e-05}
          16: {no_reference: 0.00528838849358, as_expected: 0.990933525814, displaced: 0.00242876937383, gone: 0.00121438468692, all_shifted: 0.00013493163188}
          32: {no_reference: 1.42810819348e-05, as_expected: 0.982958111947, displaced: 0.0109463187672, gone: 0.00547315938362, all_shifted: 0.000608128820402}
        displaced:
          1: {no_reference: 0.0411873840445, as_expected: 0.000579406068757, displaced: 0.862779428699, gone: 0.0951640781535, all_shifted: 0.000289703034379}
          2: {no_reference: 0.0139455782313, as_expected: 0.0174676362846, displaced: 0.912872354725, gone: 0.0554936626325, all_shifted: 0.000220768127045}
          4: {no_reference: 0.0100985221675, as_expected: 0.000302316882259, displaced: 0.96310952297, gone: 0.0263384795387, all_shifted: 0.00015115844113}
          8: {no_reference: 0.015291750503, as_expected: 0.000253049867347, displaced: 0.923250969795, gone: 0.0610777049006, all_shifted: 0.000126524933673}
          16: {no_reference: 0.00160213618158, as_expected: 0.000350288957629, displaced: 0.940339505655, gone: 0.0575329247269, all_shifted: 0.000175144478815}
          32: {no_reference: 0.00349854227405, as_expected: 0.000588468612326, displaced: 0.989734068684, gone: 0.00588468612326, all_shifted: 0.000294234306163}
        gone:
          1: {no_reference: 0.0224740515424, as_expected: 0.0200846847317, displaced: 0.0413638276781, gone: 0.91590679916, all_shifted: 0.0001706368878}
          2: {no_reference: 0.00258400085532, as_expected: 0.0140315117802, displaced: 0.0835930211208, gone: 0.899672256332, all_shifted: 0.000119209912094}
          4: {no_reference: 0.0086627228223, as_expected: 0.000264721474201, displaced: 0.0315118011803, gone: 0.959472514032, all_shifted: 8.82404914004e-05}
          8: {no_reference: 0.0006460475491, as_expected: 0.000186771019406, displaced: 0.00795048352693, gone: 0.991154440898, all_shifted: 6.22570064687e-05}
          16: {no_reference: 0.000583099326367, as_expected: 0.000137614707552, displaced: 0.000596330399393, gone: 0.998637083998, all_shifted: 4.5871569184e-05}
          32: {no_reference: 0.00241924188599, as_expected: 0.000622055072597, displaced: 0.00269557198126, gone: 0.994055779369, all_shifted: 0.000207351690866}
        all_shifted:
          1: {no_reference: 0.000497611464968, as_expected: 0.273716604581, displaced: 0.289003968134, gone: 0.436053846127, all_shifted: 0.000727969693034}
          2: {no_reference: 0.000370315508814, as_expected: 0.273751464944, displaced: 0.289040775487, gone: 0.436109381653, all_shifted: 0.000728062406767}
          4: {no_reference: 0.000286911114937, as_expected: 0.273774305478, displaced: 0.289064891688, gone: 0.436145768567, all_shifted: 0.000728123152866}
          8: {no_reference: 0.000188444578449, as_expected: 0.273801270822, displaced: 0.289093363075, gone: 0.436188726655, all_shifted: 0.000728194869207}
          16: {no_reference: 0.000175951015237, as_expected: 0.27380469222, displaced: 0.289096975562, gone: 0.436194177234, all_shifted: 0.000728203968671}
          32: {no_reference: 0.000475330354596, as_expected: 0.273722706327, displaced: 0.28901041067, gone: 0.436063566728, all_shifted: 0.000727985921082}
