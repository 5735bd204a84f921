# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1;
# autoregressive emissions, run-length classes from 1, 2, 4, 8, 16, 32 ticks; the no-evidence symbols
# unobserved, idle and no_reference tied across latents;
# per-action tables (emissions, detection, onset) smoothed towards each type's). Samples per estimate:
#   models.vision.cpt.success: 44237
#   models.vision.cpt.failure: 2113
#   models.vision.next.success: 43402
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
#   models.vision.by_action.observe.cpt.success: 5685
#   models.vision.by_action.observe.cpt.failure: 802
#   models.vision.by_action.observe.next.success: 5544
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
#   models.gripper.cpt.failure: 2668
#   models.gripper.next.success: 29369
#   models.gripper.next.failure: 2621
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
#   models.gripper.by_action.observe.cpt.failure: 1892
#   models.gripper.by_action.observe.next.success: 4463
#   models.gripper.by_action.observe.next.failure: 1848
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
#   models.localization.cpt.success: 36886
#   models.localization.cpt.failure: 2608
#   models.localization.next.success: 36107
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
#   models.localization.by_action.observe.cpt.success: 4072
#   models.localization.by_action.observe.cpt.failure: 2415
#   models.localization.by_action.observe.next.success: 3954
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
#   models.external.cpt.success: 34063
#   models.external.cpt.failure: 2183
#   models.external.next.success: 33348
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
#   models.external.by_action.observe.cpt.success: 5277
#   models.external.by_action.observe.cpt.failure: 1210
#   models.external.by_action.observe.next.success: 5138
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
  drop_radius_m: 0.25

baselines:
  flat_ticks_per_action: 20

probability_maps:  # calibrated probability = sigmoid(slope * logit(score) + intercept), the
                   # scores first conditioned on some model having failed when `conditioned`
  exact: {slope: 0.628506184044, intercept: -1.46635298111}
  paper: {slope: 0.744967772895, intercept: -0.974446046046, conditioned: true}
  flat: {slope: 1.05159851235, intercept: -1.51320496441, conditioned: true}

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
      success: {unobserved: 0.506902502157, detected: 0.427360120843, displaced: 0.0278085225592, unrecognised: 0.0125832445075, missing: 0.0253456099332}
      failure: {unobserved: 0.506902502157, detected: 0.0653928581369, displaced: 0.00058912484808, unrecognised: 0.425348140314, missing: 0.00176737454424}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.032, pose: 0.272, held: 0.264, grip: 0.104, still: 0.208, seen: 0.12}
      failure: {effect: 0.209302325581, pose: 0.0232558139535, held: 0.0232558139535, grip: 0.0232558139535, still: 0.0697674418605, seen: 0.651162790698}
    by_action:  # the emissions within these actions
      move-to-obj:
        onset: 0.269801980198
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.00110370176703, detected: 0.973808978344, displaced: 0.0147044327555, unrecognised: 0.00282367570732, missing: 0.00755921142629}
          failure: {unobserved: 0.00110370176703, detected: 0.114027644003, displaced: 3.25248139526e-05, unrecognised: 0.873696816009, missing: 0.0111393134073}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.978020655871, detected: 0.0204779269632, displaced: 3.55883398146e-06, unrecognised: 1.26176841161e-05, missing: 0.00148524064758}
              2: {unobserved: 0.993474187346, detected: 0.00506425860629, displaced: 0.00072223362292, unrecognised: 6.22789978499e-06, missing: 0.000733092525109}
              4: {unobserved: 0.980734917285, detected: 0.00582952334716, displaced: 1.09086330258e-06, unrecognised: 0.0116369319201, missing: 0.00179753658403}
              8: {unobserved: 0.980814068052, detected: 0.015501831834, displaced: 0.00131370864286, unrecognised: 2.27006769027e-06, missing: 0.00236812140349}
              16: {unobserved: 0.981599451077, detected: 0.00630547415568, displaced: 0.000511268942269, unrecognised: 0.0020448870559, missing: 0.00953891876946}
              32: {unobserved: 0.999137592443, detected: 3.10766019878e-06, displaced: 0.000107290908842, unrecognised: 9.25181280553e-07, missing: 0.000751083807091}
            detected:
              1: {unobserved: 0.000690696145652, detected: 0.936201055452, displaced: 0.00628402561046, unrecognised: 0.000735824294363, missing: 0.0560883984973}
              2: {unobserved: 0.00184808718314, detected: 0.982485570553, displaced: 0.00512514440383, unrecognised: 0.00181533342322, missing: 0.00872586443707}
              4: {unobserved: 7.89923546396e-05, detected: 0.986755410382, displaced: 0.00936020938084, unrecognised: 0.00377634964597, missing: 2.90382360961e-05}
              8: {unobserved: 0.000163450119701, detected: 0.992306791857, displaced: 0.00482246399726, unrecognised: 0.00270169062128, missing: 5.60340454e-06}
              16: {unobserved: 1.95776105877e-05, detected: 0.996986541345, displaced: 5.4704186186e-07, unrecognised: 0.00299332259748, missing: 1.14049506275e-08}
              32: {unobserved: 4.88195959277e-05, detected: 0.996819207236, displaced: 1.06337098932e-08, unrecognised: 0.00313193324526, missing: 2.92893412848e-08}
            displaced:
              1: {unobserved: 0.0068953978762, detected: 0.0229019646418, displaced: 0.934519093214, unrecognised: 1.1215254874e-05, missing: 0.0356723290135}
              2: {unobserved: 0.00533085587532, detected: 0.0337180854696, displaced: 0.958824370873, unrecognised: 8.53774039027e-06, missing: 0.00211815004166}
              4: {unobserved: 0.0016469025757, detected: 0.00101314573489, displaced: 0.993633200813, unrecognised: 7.6007046746e-06, missing: 0.00369915017221}
              8: {unobserved: 0.00167405282305, detected: 0.00189054868954, displaced: 0.942854560687, unrecognised: 3.84895319061e-06, missing: 0.0535769888476}
              16: {unobserved: 0.000153544540829, detected: 0.000135175378561, displaced: 0.709302309283, unrecognised: 0.0725865527001, missing: 0.217822418098}
              32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
            unrecognised:
              1: {unobserved: 0.0136710375024, detected: 0.867411373026, displaced: 0.0308344849631, unrecognised: 0.0347433890319, missing: 0.0533397154762}
              2: {unobserved: 0.0101638715529, detected: 0.328827204984, displaced: 0.0210558351547, unrecognised: 0.593963902278, missing: 0.0459891860301}
              4: {unobserved: 0.0214362582489, detected: 0.168639549014, displaced: 0.000584821475275, unrecognised: 0.802321513558, missing: 0.00701785770329}
              8: {unobserved: 0.00935364553946, detected: 0.0941158683901, displaced: 0.000517814475435, unrecognised: 0.88979889789, missing: 0.00621377370522}
              16: {unobserved: 0.00261786569855, detected: 0.0467986997422, displaced: 0.00096492164417, unrecognised: 0.938039453185, missing: 0.01157905973}
              32: {unobserved: 0.00674918500407, detected: 0.377824819822, displaced: 0.00779020247056, unrecognised: 0.514153363057, missing: 0.0934824296467}
            missing:
              1: {unobserved: 0.00534477271637, detected: 0.679332000678, displaced: 0.0369063783577, unrecognised: 0.00788551041286, missing: 0.270531337835}
              2: {unobserved: 0.00172768408063, detected: 0.336840884372, displaced: 0.00291551829199, unrecognised: 0.0211950670919, missing: 0.637320846163}
              4: {unobserved: 0.0107165561711, detected: 0.302573957058, displaced: 0.00970766131353, unrecognised: 0.0389165593724, missing: 0.638085266085}
              8: {unobserved: 0.000982800982801, detected: 0.0344382199418, displaced: 0.00743654864823, unrecognised: 0.00191511238728, missing: 0.95522731804}
              16: {unobserved: 0.000777831793875, detected: 0.00509149645889, displaced: 0.00035113768682, unrecognised: 0.00150487580066, missing: 0.99227465826}
              32: {unobserved: 0.00309477756286, detected: 0.0220413632656, displaced: 0.00152009401831, unrecognised: 0.00651468864992, missing: 0.966829076503}
          failure:
            unobserved:
              1: {unobserved: 0.978020655871, detected: 0.000171085870617, displaced: 0.000171085870617, unrecognised: 0.000513257611852, missing: 0.0211239147757}
              2: {unobserved: 0.993474187346, detected: 0.000932258950587, displaced: 0.000932258950587, unrecognised: 0.00279677685176, missing: 0.00186451790117}
              4: {unobserved: 0.980734917285, detected: 0.00275215467351, displaced: 0.00275215467351, unrecognised: 0.00825646402054, missing: 0.00550430934703}
              8: {unobserved: 0.980814068052, detected: 0.000149342121025, displaced: 0.000149342121025, unrecognised: 0.0185885634639, missing: 0.00029868424205}
              16: {unobserved: 0.981599451077, detected: 0.000143228747588, displaced: 0.000143228747588, unrecognised: 0.017827633933, missing: 0.000286457495177}
              32: {unobserved: 0.999137592443, detected: 0.00012320107963, displaced: 0.00012320107963, unrecognised: 0.000369603238891, missing: 0.000246402159261}
            detected:
              1: {unobserved: 0.000690696145652, detected: 0.189549007161, displaced: 0.000180179894475, unrecognised: 0.726455662408, missing: 0.0831244543904}
              2: {unobserved: 0.00184808718314, detected: 0.459946647043, displaced: 0.000467784645859, unrecognised: 0.536801911836, missing: 0.000935569291717}
              4: {unobserved: 7.89923546396e-05, detected: 0.135643129395, displaced: 0.000385890686371, unrecognised: 0.863120206191, missing: 0.000771781372743}
              8: {unobserved: 0.000163450119701, detected: 0.312307745405, displaced: 0.000973165299503, unrecognised: 0.684609308577, missing: 0.00194633059901}
              16: {unobserved: 1.95776105877e-05, detected: 0.316895204278, displaced: 0.00704211565063, unrecognised: 0.661958871159, missing: 0.0140842313013}
              32: {unobserved: 4.88195959277e-05, detected: 0.316885937452, displaced: 0.00704190972116, unrecognised: 0.661939513789, missing: 0.0140838194423}
            displaced:
              1: {unobserved: 0.0068953978762, detected: 0.131702044009, displaced: 0.00118650490098, unrecognised: 0.856656538511, missing: 0.00355951470295}
              2: {unobserved: 0.00533085587532, detected: 0.131909528074, displaced: 0.00118837412679, unrecognised: 0.858006119544, missing: 0.00356512238038}
              4: {unobserved: 0.0016469025757, detected: 0.13239808102, displaced: 0.00119277550469, unrecognised: 0.861183914385, missing: 0.00357832651407}
              8: {unobserved: 0.00167405282305, detected: 0.13239448045, displaced: 0.00119274306712, unrecognised: 0.861160494458, missing: 0.00357822920135}
              16: {unobserved: 0.000153544540829, detected: 0.132596124918, displaced: 0.00119455968394, unrecognised: 0.862472091806, missing: 0.00358367905182}
              32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
            unrecognised:
              1: {unobserved: 0.0136710375024, detected: 0.065403011932, displaced: 8.73042509911e-06, unrecognised: 0.920908489715, missing: 8.73042509911e-06}
              2: {unobserved: 0.0101638715529, detected: 0.095290303079, displaced: 8.54328923012e-06, unrecognised: 0.89452873879, missing: 8.54328923012e-06}
              4: {unobserved: 0.0214362582489, detected: 0.0449177503179, displaced: 3.42581002314e-05, unrecognised: 0.933577475233, missing: 3.42581002314e-05}
              8: {unobserved: 0.00935364553946, detected: 0.146566776577, displaced: 3.53019362429e-05, unrecognised: 0.844008974011, missing: 3.53019362429e-05}
              16: {unobserved: 0.00261786569855, detected: 0.00354203820951, displaced: 5.71296485405e-05, unrecognised: 0.993725836795, missing: 5.71296485405e-05}
              32: {unobserved: 0.00674918500407, detected: 0.0075477368716, displaced: 0.000121737691477, unrecognised: 0.985459602741, missing: 0.000121737691477}
            missing:
              1: {unobserved: 0.00534477271637, detected: 0.137011844323, displaced: 0.137011844323, unrecognised: 0.583619694316, missing: 0.137011844323}
              2: {unobserved: 0.00172768408063, detected: 0.199654463184, displaced: 0.199654463184, unrecognised: 0.399308926368, missing: 0.199654463184}
              4: {unobserved: 0.0107165561711, detected: 0.197856688766, displaced: 0.197856688766, unrecognised: 0.395713377532, missing: 0.197856688766}
              8: {unobserved: 0.000982800982801, detected: 0.199803439803, displaced: 0.199803439803, unrecognised: 0.399606879607, missing: 0.199803439803}
              16: {unobserved: 0.000777831793875, detected: 0.199844433641, displaced: 0.199844433641, unrecognised: 0.399688867282, missing: 0.199844433641}
              32: {unobserved: 0.00309477756286, detected: 0.199381044487, displaced: 0.199381044487, unrecognised: 0.398762088975, missing: 0.199381044487}
        detection:
          success: {effect: 0.00331034482759, pose: 0.597103448276, held: 0.0273103448276, grip: 0.0107586206897, still: 0.228413793103, seen: 0.133103448276}
          failure: {effect: 0.0448504983389, pose: 0.00498338870432, held: 0.00498338870432, grip: 0.00498338870432, still: 0.0506644518272, seen: 0.889534883721}
      observe:
        onset: 0.000553901544001
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.240891030479, detected: 0.480420636305, displaced: 0.177949293213, unrecognised: 0.00677232739732, missing: 0.093966712606}
          failure: {unobserved: 0.240891030479, detected: 0.100756225686, displaced: 3.3601288478e-06, unrecognised: 0.657198584554, missing: 0.00115079915227}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.894732743934, detected: 0.105200152421, displaced: 1.590568809e-07, unrecognised: 5.63928941374e-07, missing: 6.63806589519e-05}
              2: {unobserved: 0.962486323339, detected: 0.0291770208613, displaced: 0.00416811516224, unrecognised: 1.55079598933e-07, missing: 0.00416838555744}
              4: {unobserved: 0.964336500406, detected: 0.0236928187596, displaced: 1.288525581e-08, unrecognised: 0.00249985126476, missing: 0.00947081668461}
              8: {unobserved: 0.923140294268, detected: 0.0551529742233, displaced: 0.00834788207547, unrecognised: 1.89253949268e-08, missing: 0.0133588305079}
              16: {unobserved: 0.769057439717, detected: 0.2128622889, displaced: 0.0118304373501, unrecognised: 6.04025656173e-05, missing: 0.00618943146705}
              32: {unobserved: 0.999137592443, detected: 3.10766019878e-06, displaced: 0.000107290908842, unrecognised: 9.25181280553e-07, missing: 0.000751083807091}
            detected:
              1: {unobserved: 0.0866434085114, detected: 0.852141942557, displaced: 0.0447881917906, unrecognised: 0.0142237716936, missing: 0.00220268544702}
              2: {unobserved: 0.0248561269576, detected: 0.950625192567, displaced: 0.0236167804866, unrecognised: 0.000285676944169, missing: 0.000616223044689}
              4: {unobserved: 0.0133171634176, detected: 0.972939697799, displaced: 0.0113165727849, unrecognised: 0.00235659187239, missing: 6.99741258966e-05}
              8: {unobserved: 0.000447939103553, detected: 0.993570628776, displaced: 0.0029566369352, unrecognised: 0.00154131661044, missing: 0.00148347857518}
              16: {unobserved: 7.66884932825e-05, detected: 0.997534215552, displaced: 2.15215063628e-06, unrecognised: 0.00238689893506, missing: 4.48689094219e-08}
              32: {unobserved: 0.00046285920696, detected: 0.99944209822, displaced: 1.02741199572e-07, unrecognised: 9.46568426581e-05, missing: 2.82988918118e-07}
            displaced:
              1: {unobserved: 0.0175281266569, detected: 0.19029239468, displaced: 0.759648292137, unrecognised: 5.53655498439e-06, missing: 0.0325256499715}
              2: {unobserved: 0.0221323423501, detected: 0.0440318500742, displaced: 0.911996908961, unrecognised: 3.15284542213e-06, missing: 0.0218357457697}
              4: {unobserved: 0.000370825745521, detected: 0.00704943095078, displaced: 0.964450746749, unrecognised: 1.5104889802e-06, missing: 0.0281274860655}
              8: {unobserved: 0.000318867204391, detected: 0.0180227878747, displaced: 0.967982689745, unrecognised: 6.64581730917e-07, missing: 0.0136749905942}
              16: {unobserved: 1.00946237915e-05, detected: 6.66387087862e-06, displaced: 0.999751107867, unrecognised: 5.72599245768e-05, missing: 0.000174873713781}
              32: {unobserved: 2.5456068611e-05, detected: 1.71403640344e-05, displaced: 0.999944548294, unrecognised: 1.22431171674e-06, missing: 1.16309613091e-05}
            unrecognised:
              1: {unobserved: 0.0191884058006, detected: 0.552417999292, displaced: 0.00131400791668, unrecognised: 0.227487726956, missing: 0.199591860035}
              2: {unobserved: 0.0126940720075, detected: 0.419792162505, displaced: 0.100550993336, unrecognised: 0.446511326746, missing: 0.0204514454058}
              4: {unobserved: 0.0126224040338, detected: 0.0932502212515, displaced: 0.000323380442374, unrecognised: 0.889923428964, missing: 0.00388056530849}
              8: {unobserved: 0.00806904598571, detected: 0.163952668671, displaced: 0.000171421910746, unrecognised: 0.825749800504, missing: 0.00205706292895}
              16: {unobserved: 0.000183067531367, detected: 0.0137724078629, displaced: 0.000283967172431, unrecognised: 0.982352951364, missing: 0.00340760606918}
              32: {unobserved: 0.00105456015689, detected: 0.37999101045, displaced: 0.00783486619485, unrecognised: 0.51710116886, missing: 0.0940183943382}
            missing:
              1: {unobserved: 0.0695150141902, detected: 0.0891203200905, displaced: 0.0959815585886, unrecognised: 0.0572460556498, missing: 0.688137051481}
              2: {unobserved: 0.000748663101604, detected: 0.0741260698268, displaced: 0.0374648093137, unrecognised: 0.0262708689785, missing: 0.861389588779}
              4: {unobserved: 0.00129540788881, detected: 0.00949516023289, displaced: 0.0122982848064, unrecognised: 0.00271590080205, missing: 0.97419524627}
              8: {unobserved: 7.17372980147e-05, detected: 0.0013044330089, displaced: 0.00785717385413, unrecognised: 7.25396323603e-05, missing: 0.990694116207}
              16: {unobserved: 4.15952830949e-05, detected: 0.000139873447106, displaced: 9.64644462802e-06, unrecognised: 4.13419055487e-05, missing: 0.99976754292}
              32: {unobserved: 0.000658463311247, detected: 0.00262321048684, displaced: 0.000180911068058, unrecognised: 0.000775333148821, missing: 0.995762081985}
          failure:
            unobserved:
              1: {unobserved: 0.894732743934, detected: 9.54684388797e-05, displaced: 9.54684388797e-05, unrecognised: 0.000286405316639, missing: 0.104789913871}
              2: {unobserved: 0.962486323339, detected: 0.00535909666579, displaced: 0.00535909666579, unrecognised: 0.0160772899974, missing: 0.0107181933316}
              4: {unobserved: 0.964336500406, detected: 0.00509478565632, displaced: 0.00509478565632, unrecognised: 0.015284356969, missing: 0.0101895713126}
              8: {unobserved: 0.923140294268, detected: 5.23682855618e-05, displaced: 5.23682855618e-05, unrecognised: 0.0766502325898, missing: 0.000104736571124}
              16: {unobserved: 0.769057439717, detected: 0.000151453894403, displaced: 0.000151453894403, unrecognised: 0.230336744705, missing: 0.000302907788806}
              32: {unobserved: 0.999137592443, detected: 0.00012320107963, displaced: 0.00012320107963, unrecognised: 0.000369603238891, missing: 0.000246402159261}
            detected:
              1: {unobserved: 0.0866434085114, detected: 0.286087230336, displaced: 3.60298808231e-05, unrecognised: 0.626122743941, missing: 0.00111058733053}
              2: {unobserved: 0.0248561269576, detected: 0.459870428551, displaced: 0.000136519151729, unrecognised: 0.514863887036, missing: 0.000273038303459}
              4: {unobserved: 0.0133171634176, detected: 0.426180645025, displaced: 0.000508165219538, unrecognised: 0.558977695899, missing: 0.00101633043908}
              8: {unobserved: 0.000447939103553, detected: 0.286263133302, displaced: 0.00217736642946, unrecognised: 0.706756828306, missing: 0.00435473285892}
              16: {unobserved: 7.66884932825e-05, detected: 0.316877105759, displaced: 0.00704171346131, unrecognised: 0.661921065364, missing: 0.0140834269226}
              32: {unobserved: 0.00046285920696, detected: 0.316754727716, displaced: 0.00703899394925, unrecognised: 0.661665431229, missing: 0.0140779878985}
            displaced:
              1: {unobserved: 0.0175281266569, detected: 0.130291968866, displaced: 0.00117380152132, unrecognised: 0.847484698392, missing: 0.00352140456395}
              2: {unobserved: 0.0221323423501, detected: 0.129681373954, displaced: 0.00116830066625, unrecognised: 0.843513081031, missing: 0.00350490199875}
              4: {unobserved: 0.000370825745521, detected: 0.132567309847, displaced: 0.00119430008872, unrecognised: 0.862284664052, missing: 0.00358290026615}
              8: {unobserved: 0.000318867204391, detected: 0.132574200407, displaced: 0.00119436216583, unrecognised: 0.862329483726, missing: 0.00358308649748}
              16: {unobserved: 1.00946237915e-05, detected: 0.132615148742, displaced: 0.00119473106974, unrecognised: 0.862595832356, missing: 0.00358419320923}
              32: {unobserved: 2.5456068611e-05, detected: 0.132613111561, displaced: 0.00119471271676, unrecognised: 0.862582581504, missing: 0.00358413815029}
            unrecognised:
              1: {unobserved: 0.0191884058006, detected: 0.276085899434, displaced: 3.14712568549e-06, unrecognised: 0.704719400514, missing: 3.14712568549e-06}
              2: {unobserved: 0.0126940720075, detected: 0.208086035701, displaced: 2.61810708423e-06, unrecognised: 0.779214656077, missing: 2.61810708423e-06}
              4: {unobserved: 0.0126224040338, detected: 0.078758723904, displaced: 3.29470396169e-06, unrecognised: 0.908612282654, missing: 3.29470396169e-06}
              8: {unobserved: 0.00806904598571, detected: 0.0256142379475, displaced: 2.28269427784e-06, unrecognised: 0.966312150678, missing: 2.28269427784e-06}
              16: {unobserved: 0.000183067531367, detected: 0.000140545940782, displaced: 2.26687001262e-06, unrecognised: 0.999671852788, missing: 2.26687001262e-06}
              32: {unobserved: 0.00105456015689, detected: 0.000639329854618, displaced: 1.03117718487e-05, unrecognised: 0.998285486445, missing: 1.03117718487e-05}
            missing:
              1: {unobserved: 0.0695150141902, detected: 0.154700264512, displaced: 0.154700264512, unrecognised: 0.466384192274, missing: 0.154700264512}
              2: {unobserved: 0.000748663101604, detected: 0.19985026738, displaced: 0.19985026738, unrecognised: 0.399700534759, missing: 0.19985026738}
              4: {unobserved: 0.00129540788881, detected: 0.199740918422, displaced: 0.199740918422, unrecognised: 0.399481836844, missing: 0.199740918422}
              8: {unobserved: 7.17372980147e-05, detected: 0.19998565254, displaced: 0.19998565254, unrecognised: 0.399971305081, missing: 0.19998565254}
              16: {unobserved: 4.15952830949e-05, detected: 0.199991680943, displaced: 0.199991680943, unrecognised: 0.399983361887, missing: 0.199991680943}
              32: {unobserved: 0.000658463311247, detected: 0.199868307338, displaced: 0.199868307338, unrecognised: 0.399736614676, missing: 0.199868307338}
      pick-up:
        onset: 0.0701358507944
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.746676251373, detected: 0.24205802915, displaced: 0.00450689534568, unrecognised: 0.00458106479137, missing: 0.00217775934004}
          failure: {unobserved: 0.746676251373, detected: 0.0397972777999, displaced: 9.5098698613e-06, unrecognised: 0.213488431348, missing: 2.85296095839e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.994281664572, detected: 0.000620737511213, displaced: 1.07877215914e-07, unrecognised: 3.82473765513e-07, missing: 0.00509710756561}
              2: {unobserved: 0.999816604797, detected: 0.000142321084954, displaced: 2.02969636418e-05, unrecognised: 1.75022944777e-07, missing: 2.06021318532e-05}
              4: {unobserved: 0.999770926484, detected: 6.93165677427e-05, displaced: 1.297102619e-08, unrecognised: 0.000138370177409, missing: 2.13738000479e-05}
              8: {unobserved: 0.999883862397, detected: 9.3836754443e-05, displaced: 7.95223149431e-06, unrecognised: 1.37413298442e-08, missing: 1.43348753238e-05}
              16: {unobserved: 0.999939808476, detected: 2.06263466003e-05, displaced: 1.67245319683e-06, unrecognised: 6.68919547239e-06, missing: 3.12035288502e-05}
              32: {unobserved: 0.997487096305, detected: 4.87815240028e-09, displaced: 0.000314112161247, unrecognised: 1.45227437871e-09, missing: 0.0021987852032}
            detected:
              1: {unobserved: 0.0248399868108, detected: 0.968308595838, displaced: 0.000231647066522, unrecognised: 0.00517300412364, missing: 0.001446766161}
              2: {unobserved: 0.0243615182234, detected: 0.966084100213, displaced: 0.00230852477767, unrecognised: 0.00689297629087, missing: 0.00035288049519}
              4: {unobserved: 0.00131311206995, detected: 0.988755709624, displaced: 0.00493805059197, unrecognised: 0.0049550260475, missing: 3.81016668792e-05}
              8: {unobserved: 0.115025453568, detected: 0.851912876385, displaced: 0.000955738135629, unrecognised: 0.0283255827181, missing: 0.00378034919298}
              16: {unobserved: 0.0409135666067, detected: 0.928628645413, displaced: 3.97920747969e-06, unrecognised: 0.0304537258127, missing: 8.29601315853e-08}
              32: {unobserved: 0.010969763205, detected: 0.984619262353, displaced: 4.76827165192e-06, unrecognised: 0.00439307251025, missing: 1.31336605149e-05}
            displaced:
              1: {unobserved: 0.0701125066275, detected: 0.0593855533029, displaced: 0.777973327205, unrecognised: 2.90815275696e-05, missing: 0.0924995313375}
              2: {unobserved: 0.0606617117506, detected: 0.0123621459836, displaced: 0.921932059702, unrecognised: 2.02498306517e-05, missing: 0.005023832733}
              4: {unobserved: 0.0406151802913, detected: 0.00141233426047, displaced: 0.95280524141, unrecognised: 1.05954506305e-05, missing: 0.00515664858754}
              8: {unobserved: 0.0987456344864, detected: 0.00476247962141, displaced: 0.890606657629, unrecognised: 9.69589476083e-06, missing: 0.00587553236867}
              16: {unobserved: 0.000153544540829, detected: 0.000135175378561, displaced: 0.995002492499, unrecognised: 0.00116150689622, missing: 0.00354728068585}
              32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
            unrecognised:
              1: {unobserved: 0.327357915983, detected: 0.546361947488, displaced: 0.000387337955306, unrecognised: 0.109671514552, missing: 0.0162212840213}
              2: {unobserved: 0.148488100911, detected: 0.380458296024, displaced: 0.0150049820253, unrecognised: 0.423275429919, missing: 0.0327731911213}
              4: {unobserved: 0.143336920516, detected: 0.147631952031, displaced: 0.000511969680238, unrecognised: 0.70237552161, missing: 0.00614363616286}
              8: {unobserved: 0.101963399274, detected: 0.085317524405, displaced: 0.000469407018188, unrecognised: 0.806616785085, missing: 0.00563288421826}
              16: {unobserved: 0.00261786569855, detected: 0.0467986997422, displaced: 0.00096492164417, unrecognised: 0.938039453185, missing: 0.01157905973}
              32: {unobserved: 0.00674918500407, detected: 0.377824819822, displaced: 0.00779020247056, unrecognised: 0.514153363057, missing: 0.0934824296467}
            missing:
              1: {unobserved: 0.378941849142, detected: 0.127634968968, displaced: 0.00764544694587, unrecognised: 0.0316838793738, missing: 0.45409385557}
              2: {unobserved: 0.0614658697704, detected: 0.0921920795027, displaced: 0.00523801021776, unrecognised: 0.0380789852353, missing: 0.803025055274}
              4: {unobserved: 0.124581301052, detected: 0.0719530357633, displaced: 0.0931947334005, unrecognised: 0.0205807277335, missing: 0.689690202051}
              8: {unobserved: 0.000982800982801, detected: 0.0344382199418, displaced: 0.00743654864823, unrecognised: 0.00191511238728, missing: 0.95522731804}
              16: {unobserved: 0.000777831793875, detected: 0.00509149645889, displaced: 0.00035113768682, unrecognised: 0.00150487580066, missing: 0.99227465826}
              32: {unobserved: 0.00309477756286, detected: 0.0220413632656, displaced: 0.00152009401831, unrecognised: 0.00651468864992, missing: 0.966829076503}
          failure:
            unobserved:
              1: {unobserved: 0.994281664572, detected: 4.45111732823e-05, displaced: 4.45111732823e-05, unrecognised: 0.000133533519847, missing: 0.0054957795614}
              2: {unobserved: 0.999816604797, detected: 2.61993147706e-05, displaced: 2.61993147706e-05, unrecognised: 7.85979443117e-05, missing: 5.23986295412e-05}
              4: {unobserved: 0.999770926484, detected: 3.27247880323e-05, displaced: 3.27247880323e-05, unrecognised: 9.81743640968e-05, missing: 6.54495760645e-05}
              8: {unobserved: 0.999883862397, detected: 9.04007996519e-07, displaced: 9.04007996519e-07, unrecognised: 0.000112521570605, missing: 1.80801599304e-06}
              16: {unobserved: 0.999939808476, detected: 4.68527142913e-07, displaced: 4.68527142913e-07, unrecognised: 5.83174155479e-05, missing: 9.37054285826e-07}
              32: {unobserved: 0.997487096305, detected: 0.000358986242125, displaced: 0.000358986242125, unrecognised: 0.00107695872638, missing: 0.000717972484251}
            detected:
              1: {unobserved: 0.0248399868108, detected: 0.30856925684, displaced: 0.000208138898249, unrecognised: 0.659966930857, missing: 0.00641568659413}
              2: {unobserved: 0.0243615182234, detected: 0.404369223793, displaced: 0.000411260121938, unrecognised: 0.570035477618, missing: 0.000822520243876}
              4: {unobserved: 0.00131311206995, detected: 0.116812256984, displaced: 0.000617661068143, unrecognised: 0.880021647742, missing: 0.00123532213629}
              8: {unobserved: 0.115025453568, detected: 0.214625514909, displaced: 0.00094884812358, unrecognised: 0.667502487152, missing: 0.00189769624716}
              16: {unobserved: 0.0409135666067, detected: 0.303935841568, displaced: 0.00675412981263, unrecognised: 0.634888202387, missing: 0.0135082596253}
              32: {unobserved: 0.010969763205, detected: 0.313425075041, displaced: 0.00696500166757, unrecognised: 0.654710156752, missing: 0.0139300033351}
            displaced:
              1: {unobserved: 0.0701125066275, detected: 0.1233184131, displaced: 0.00111097669459, unrecognised: 0.802125173495, missing: 0.00333293008377}
              2: {unobserved: 0.0606617117506, detected: 0.12457174432, displaced: 0.00112226796685, unrecognised: 0.810277472062, missing: 0.00336680390054}
              4: {unobserved: 0.0406151802913, detected: 0.127230244908, displaced: 0.00114621842259, unrecognised: 0.827569701111, missing: 0.00343865526777}
              8: {unobserved: 0.0987456344864, detected: 0.119521188258, displaced: 0.00107676746178, unrecognised: 0.777426107408, missing: 0.00323030238535}
              16: {unobserved: 0.000153544540829, detected: 0.132596124918, displaced: 0.00119455968394, unrecognised: 0.862472091806, missing: 0.00358367905182}
              32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
            unrecognised:
              1: {unobserved: 0.327357915983, detected: 0.123515662203, displaced: 8.16210718237e-06, unrecognised: 0.5491100976, missing: 8.16210718237e-06}
              2: {unobserved: 0.148488100911, detected: 0.0608835993228, displaced: 8.53350040491e-06, unrecognised: 0.790611232765, missing: 8.53350040491e-06}
              4: {unobserved: 0.143336920516, detected: 0.0988648311496, displaced: 1.27297506675e-05, unrecognised: 0.757772788833, missing: 1.27297506675e-05}
              8: {unobserved: 0.101963399274, detected: 0.0317472781068, displaced: 5.1439176231e-05, unrecognised: 0.866186444267, missing: 5.1439176231e-05}
              16: {unobserved: 0.00261786569855, detected: 0.00354203820951, displaced: 5.71296485405e-05, unrecognised: 0.993725836795, missing: 5.71296485405e-05}
              32: {unobserved: 0.00674918500407, detected: 0.0075477368716, displaced: 0.000121737691477, unrecognised: 0.985459602741, missing: 0.000121737691477}
            missing:
              1: {unobserved: 0.378941849142, detected: 0.103255680296, displaced: 0.103255680296, unrecognised: 0.31129110997, missing: 0.103255680296}
              2: {unobserved: 0.0614658697704, detected: 0.187706826046, displaced: 0.187706826046, unrecognised: 0.375413652092, missing: 0.187706826046}
              4: {unobserved: 0.124581301052, detected: 0.17508373979, displaced: 0.17508373979, unrecognised: 0.350167479579, missing: 0.17508373979}
              8: {unobserved: 0.000982800982801, detected: 0.199803439803, displaced: 0.199803439803, unrecognised: 0.399606879607, missing: 0.199803439803}
              16: {unobserved: 0.000777831793875, detected: 0.199844433641, displaced: 0.199844433641, unrecognised: 0.399688867282, missing: 0.199844433641}
              32: {unobserved: 0.00309477756286, detected: 0.199381044487, displaced: 0.199381044487, unrecognised: 0.398762088975, missing: 0.199381044487}
        detection:
          success: {effect: 0.0248333333333, pose: 0.034, held: 0.616333333333, grip: 0.138, still: 0.171833333333, seen: 0.015}
          failure: {effect: 0.125581395349, pose: 0.0139534883721, held: 0.0139534883721, grip: 0.0139534883721, still: 0.141860465116, seen: 0.690697674419}
      put-down:
        onset: 0.00208441896821
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.998424608633, detected: 0.00136536779822, displaced: 8.88451199974e-05, unrecognised: 4.02020591293e-05, missing: 8.09763895628e-05}
          failure: {unobserved: 0.998424608633, detected: 0.000208922869447, displaced: 1.88218801304e-06, unrecognised: 0.00135893974541, missing: 5.64656403911e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.995372769657, detected: 0.00431114251856, displaced: 7.49228206624e-07, unrecognised: 2.65635455076e-06, missing: 0.000312682241595}
              2: {unobserved: 0.999247021617, detected: 0.000584337531495, displaced: 8.33346487984e-05, unrecognised: 7.18603821345e-07, missing: 8.4587599051e-05}
              4: {unobserved: 0.999027016025, detected: 0.000294420371069, displaced: 5.50941061909e-08, unrecognised: 0.000587723834348, missing: 9.07846759611e-05}
              8: {unobserved: 0.999502955131, detected: 0.000401601860984, displaced: 3.40339026648e-05, unrecognised: 5.88100437893e-08, missing: 6.13502954272e-05}
              16: {unobserved: 0.99975852298, detected: 8.27490046678e-05, displaced: 6.7095661715e-06, unrecognised: 2.68357881352e-05, missing: 0.000125182661017}
              32: {unobserved: 0.99999469614, detected: 1.91123013455e-08, displaced: 6.59845687836e-07, unrecognised: 5.6899217746e-09, missing: 4.61921160571e-06}
            detected:
              1: {unobserved: 0.0234836689522, detected: 0.84786725676, displaced: 0.0111116561833, unrecognised: 0.0481388783349, missing: 0.0693985397696}
              2: {unobserved: 0.0108852309885, detected: 0.937234477368, displaced: 0.00583087955481, unrecognised: 0.0145861575438, missing: 0.0314632545448}
              4: {unobserved: 0.00859436818479, detected: 0.968591747923, displaced: 0.00690697647495, unrecognised: 0.00968086735393, missing: 0.00622604006328}
              8: {unobserved: 0.0307286225037, detected: 0.954419119621, displaced: 0.00278351968229, unrecognised: 0.00997401537818, missing: 0.00209472281485}
              16: {unobserved: 0.00657220387431, detected: 0.986310325862, displaced: 0.000366740448822, unrecognised: 0.00674308386129, missing: 7.64595363454e-06}
              32: {unobserved: 0.010969763205, detected: 0.984619262353, displaced: 4.76827165192e-06, unrecognised: 0.00439307251025, missing: 1.31336605149e-05}
            displaced:
              1: {unobserved: 0.0262025119295, detected: 0.151598207593, displaced: 0.785994158504, unrecognised: 7.423871983e-05, missing: 0.0361308832537}
              2: {unobserved: 0.0213234235013, detected: 0.03656872706, displaced: 0.927186841486, unrecognised: 5.99014549006e-05, missing: 0.0148611064981}
              4: {unobserved: 0.00559946875736, detected: 0.0058802563939, displaced: 0.967006444416, unrecognised: 4.41141789592e-05, missing: 0.021469716254}
              8: {unobserved: 0.00736583242143, detected: 0.0147570584089, displaced: 0.959641092612, unrecognised: 3.00437790156e-05, missing: 0.018205972779}
              16: {unobserved: 0.000291734627574, detected: 0.000378509742737, displaced: 0.986144499592, unrecognised: 0.00325237984281, missing: 0.0099328761947}
              32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
            unrecognised:
              1: {unobserved: 0.0861275362654, detected: 0.528521895149, displaced: 0.00363581540359, unrecognised: 0.229450836097, missing: 0.152263917085}
              2: {unobserved: 0.0345571632798, detected: 0.320723663693, displaced: 0.0205369400419, unrecognised: 0.579326393778, missing: 0.0448558392074}
              4: {unobserved: 0.0300107615484, detected: 0.167161872796, displaced: 0.000579697073608, unrecognised: 0.795291303699, missing: 0.00695636488329}
              8: {unobserved: 0.0121597392013, detected: 0.0938492768455, displaced: 0.000516347720007, unrecognised: 0.887278463593, missing: 0.00619617264008}
              16: {unobserved: 0.00261786569855, detected: 0.0467986997422, displaced: 0.00096492164417, unrecognised: 0.938039453185, missing: 0.01157905973}
              32: {unobserved: 0.00674918500407, detected: 0.377824819822, displaced: 0.00779020247056, unrecognised: 0.514153363057, missing: 0.0934824296467}
            missing:
              1: {unobserved: 0.0336720681132, detected: 0.363001774411, displaced: 0.0217441256887, unrecognised: 0.0901109196477, missing: 0.491471112139}
              2: {unobserved: 0.00449197860963, detected: 0.215664453255, displaced: 0.0122532501257, unrecognised: 0.0890779725934, missing: 0.678512345417}
              4: {unobserved: 0.0117882117882, detected: 0.16341651609, displaced: 0.0116597095409, unrecognised: 0.0467420281734, missing: 0.766393534407}
              8: {unobserved: 0.000982800982801, detected: 0.0344382199418, displaced: 0.00743654864823, unrecognised: 0.00191511238728, missing: 0.95522731804}
              16: {unobserved: 0.000777831793875, detected: 0.00509149645889, displaced: 0.00035113768682, unrecognised: 0.00150487580066, missing: 0.99227465826}
              32: {unobserved: 0.00309477756286, detected: 0.0220413632656, displaced: 0.00152009401831, unrecognised: 0.00651468864992, missing: 0.966829076503}
          failure:
            unobserved:
              1: {unobserved: 0.995372769657, detected: 3.60180780247e-05, displaced: 3.60180780247e-05, unrecognised: 0.000108054234074, missing: 0.00444713995279}
              2: {unobserved: 0.999247021617, detected: 0.000107568340452, displaced: 0.000107568340452, unrecognised: 0.000322705021357, missing: 0.000215136680905}
              4: {unobserved: 0.999027016025, detected: 0.000138997710783, displaced: 0.000138997710783, unrecognised: 0.00041699313235, missing: 0.000277995421567}
              8: {unobserved: 0.999502955131, detected: 3.86896686593e-06, displaced: 3.86896686593e-06, unrecognised: 0.000481569001656, missing: 7.73793373186e-06}
              16: {unobserved: 0.99975852298, detected: 1.8796423568e-06, displaced: 1.8796423568e-06, unrecognised: 0.000233958450564, missing: 3.75928471361e-06}
              32: {unobserved: 0.99999469614, detected: 7.57694216665e-07, displaced: 7.57694216665e-07, unrecognised: 2.27308264999e-06, missing: 1.51538843333e-06}
            detected:
              1: {unobserved: 0.0234836689522, detected: 0.28871366513, displaced: 0.000464557308583, unrecognised: 0.67301856468, missing: 0.0143195439294}
              2: {unobserved: 0.0108852309885, detected: 0.424420940957, displaced: 0.000838469984254, unrecognised: 0.562178418102, missing: 0.00167693996851}
              4: {unobserved: 0.00859436818479, detected: 0.232926444948, displaced: 0.00123163099918, unrecognised: 0.754784293869, missing: 0.00246326199837}
              8: {unobserved: 0.0307286225037, detected: 0.277591005408, displaced: 0.00211140473914, unrecognised: 0.685346157871, missing: 0.00422280947828}
              16: {unobserved: 0.00657220387431, detected: 0.314818667786, displaced: 0.00699597039525, unrecognised: 0.657621217154, missing: 0.0139919407905}
              32: {unobserved: 0.010969763205, detected: 0.313425075041, displaced: 0.00696500166757, unrecognised: 0.654710156752, missing: 0.0139300033351}
            displaced:
              1: {unobserved: 0.0262025119295, detected: 0.129141602361, displaced: 0.0011634378591, unrecognised: 0.840002134273, missing: 0.00349031357731}
              2: {unobserved: 0.0213234235013, detected: 0.12978864993, displaced: 0.00116926711649, unrecognised: 0.844210858103, missing: 0.00350780134946}
              4: {unobserved: 0.00559946875736, detected: 0.131873905577, displaced: 0.0011880532034, unrecognised: 0.857774412852, missing: 0.00356415961019}
              8: {unobserved: 0.00736583242143, detected: 0.131639656632, displaced: 0.00118594285254, unrecognised: 0.856250739536, missing: 0.00355782855763}
              16: {unobserved: 0.000291734627574, detected: 0.132577798634, displaced: 0.00119439458228, unrecognised: 0.86235288841, missing: 0.00358318374685}
              32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
            unrecognised:
              1: {unobserved: 0.0861275362654, detected: 0.192146115562, displaced: 5.23462481114e-05, unrecognised: 0.721621655676, missing: 5.23462481114e-05}
              2: {unobserved: 0.0345571632798, detected: 0.155032069962, displaced: 4.97616163709e-05, unrecognised: 0.810311243525, missing: 4.97616163709e-05}
              4: {unobserved: 0.0300107615484, detected: 0.0812455349467, displaced: 6.19647613663e-05, unrecognised: 0.888619773982, missing: 6.19647613663e-05}
              8: {unobserved: 0.0121597392013, detected: 0.0349220059175, displaced: 5.65830938541e-05, unrecognised: 0.952805088694, missing: 5.65830938541e-05}
              16: {unobserved: 0.00261786569855, detected: 0.00354203820951, displaced: 5.71296485405e-05, unrecognised: 0.993725836795, missing: 5.71296485405e-05}
              32: {unobserved: 0.00674918500407, detected: 0.0075477368716, displaced: 0.000121737691477, unrecognised: 0.985459602741, missing: 0.000121737691477}
            missing:
              1: {unobserved: 0.0336720681132, detected: 0.160659429166, displaced: 0.160659429166, unrecognised: 0.484349644387, missing: 0.160659429166}
              2: {unobserved: 0.00449197860963, detected: 0.199101604278, displaced: 0.199101604278, unrecognised: 0.398203208556, missing: 0.199101604278}
              4: {unobserved: 0.0117882117882, detected: 0.197642357642, displaced: 0.197642357642, unrecognised: 0.395284715285, missing: 0.197642357642}
              8: {unobserved: 0.000982800982801, detected: 0.199803439803, displaced: 0.199803439803, unrecognised: 0.399606879607, missing: 0.199803439803}
              16: {unobserved: 0.000777831793875, detected: 0.199844433641, displaced: 0.199844433641, unrecognised: 0.399688867282, missing: 0.199844433641}
              32: {unobserved: 0.00309477756286, detected: 0.199381044487, displaced: 0.199381044487, unrecognised: 0.398762088975, missing: 0.199381044487}
        detection:
          success: {effect: 0.032, pose: 0.272, held: 0.264, grip: 0.104, still: 0.208, seen: 0.12}
          failure: {effect: 0.604651162791, pose: 0.0116279069767, held: 0.0116279069767, grip: 0.0116279069767, still: 0.0348837209302, seen: 0.325581395349}
      stack:
        onset: 0.0272496276176
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.664620762986, detected: 0.265262013277, displaced: 0.00280511145643, unrecognised: 0.0313961513339, missing: 0.0359159609468}
          failure: {unobserved: 0.664620762986, detected: 0.0129534222902, displaced: 0.00011669749811, unrecognised: 0.321959024731, missing: 0.000350092494331}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.998778925326, detected: 0.00113766260906, displaced: 1.9771299897e-07, unrecognised: 7.00982450894e-07, missing: 8.25133693097e-05}
              2: {unobserved: 0.999813103218, detected: 0.000145038432638, displaced: 2.06844951671e-05, unrecognised: 1.78364671646e-07, missing: 2.09954899792e-05}
              4: {unobserved: 0.964890845794, detected: 0.00378522134913, displaced: 6.81571119067e-09, unrecognised: 0.0313126950367, missing: 1.12310040886e-05}
              8: {unobserved: 0.978088751556, detected: 0.0210876980112, displaced: 5.31168275433e-06, unrecognised: 9.17850351909e-09, missing: 0.000818229571928}
              16: {unobserved: 0.964827653539, detected: 0.000525114870434, displaced: 0.000510366724112, unrecognised: 0.00611398943632, missing: 0.0280228754304}
              32: {unobserved: 0.999998132104, detected: 6.73090794668e-09, displaced: 2.32382302035e-07, unrecognised: 2.003858091e-09, missing: 1.6267788762e-06}
            detected:
              1: {unobserved: 0.00599151927486, detected: 0.696136099754, displaced: 0.00830116271412, unrecognised: 0.133774249653, missing: 0.155796968604}
              2: {unobserved: 0.000243517471777, detected: 0.840095160214, displaced: 6.62520545759e-05, unrecognised: 0.0478872851857, missing: 0.111707785074}
              4: {unobserved: 0.030969081647, detected: 0.903190381845, displaced: 0.00178711779479, unrecognised: 0.0329053596283, missing: 0.0311480590845}
              8: {unobserved: 0.0142169465173, detected: 0.970403923896, displaced: 1.93277496265e-05, unrecognised: 0.00979034742325, missing: 0.00556945441339}
              16: {unobserved: 0.0200773200456, detected: 0.964494691221, displaced: 0.00236922717578, unrecognised: 0.0130587163119, missing: 4.5246018976e-08}
              32: {unobserved: 0.0474455373406, detected: 0.942998157149, displaced: 3.24456740184e-08, unrecognised: 0.00955618369728, missing: 8.93679091383e-08}
            displaced:
              1: {unobserved: 0.0631012559648, detected: 0.388972489508, displaced: 0.535697339673, unrecognised: 2.50754295029e-05, missing: 0.0122038394248}
              2: {unobserved: 0.0142156156675, detected: 0.0182186823854, displaced: 0.960131997615, unrecognised: 2.98431383588e-05, missing: 0.00740386119376}
              4: {unobserved: 0.00399962054097, detected: 0.00326389649226, displaced: 0.980795011204, unrecognised: 2.4486026513e-05, missing: 0.0119169857362}
              8: {unobserved: 0.00409212912302, detected: 0.00566862490828, displaced: 0.983234249795, unrecognised: 1.15407088153e-05, missing: 0.00699345546482}
              16: {unobserved: 0.000162074793097, detected: 0.000145573409482, displaced: 0.994621352403, unrecognised: 0.00125085293505, missing: 0.00382014645956}
              32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
            unrecognised:
              1: {unobserved: 0.05075362319, detected: 0.471522582023, displaced: 8.77879583546e-05, unrecognised: 0.280796914134, missing: 0.196839092695}
              2: {unobserved: 0.0239344044163, detected: 0.303318553913, displaced: 0.0121166987904, unrecognised: 0.614212433377, missing: 0.0464179095032}
              4: {unobserved: 0.00468918149194, detected: 0.166349981643, displaced: 4.90211806596e-05, unrecognised: 0.828323561517, missing: 0.000588254167915}
              8: {unobserved: 0.00181488644796, detected: 0.0559088593827, displaced: 4.16061715906e-05, unrecognised: 0.941735373939, missing: 0.000499274059087}
              16: {unobserved: 0.000818083030797, detected: 0.00866353601738, displaced: 0.000178629608606, unrecognised: 0.98819619604, missing: 0.00214355530327}
              32: {unobserved: 0.00674918500407, detected: 0.377824819822, displaced: 0.00779020247056, unrecognised: 0.514153363057, missing: 0.0934824296467}
            missing:
              1: {unobserved: 0.00147684509268, detected: 0.357656276235, displaced: 0.0049682496683, unrecognised: 0.123007730964, missing: 0.512890898041}
              2: {unobserved: 0.000246812011518, detected: 0.254649241749, displaced: 0.00599513540944, unrecognised: 0.121145863312, missing: 0.617962947517}
              4: {unobserved: 0.00126754965465, detected: 0.315914129095, displaced: 0.000662087221848, unrecognised: 0.093508920673, missing: 0.588647313356}
              8: {unobserved: 0.000468000468, detected: 0.260719980724, displaced: 0.00232354747648, unrecognised: 0.000598376312066, missing: 0.735890095019}
              16: {unobserved: 0.000777831793875, detected: 0.00509149645889, displaced: 0.00035113768682, unrecognised: 0.00150487580066, missing: 0.99227465826}
              32: {unobserved: 0.00309477756286, detected: 0.0220413632656, displaced: 0.00152009401831, unrecognised: 0.00651468864992, missing: 0.966829076503}
          failure:
            unobserved:
              1: {unobserved: 0.998778925326, detected: 9.50477058986e-06, displaced: 9.50477058986e-06, unrecognised: 2.85143117696e-05, missing: 0.00117355082087}
              2: {unobserved: 0.999813103218, detected: 2.66995403509e-05, displaced: 2.66995403509e-05, unrecognised: 8.00986210528e-05, missing: 5.33990807018e-05}
              4: {unobserved: 0.964890845794, detected: 0.00501559345795, displaced: 0.00501559345795, unrecognised: 0.0150467803739, missing: 0.0100311869159}
              8: {unobserved: 0.978088751556, detected: 0.000170555817974, displaced: 0.000170555817974, unrecognised: 0.0212290251725, missing: 0.000341111635948}
              16: {unobserved: 0.964827653539, detected: 0.000273779393994, displaced: 0.000273779393994, unrecognised: 0.0340772288853, missing: 0.000547558787988}
              32: {unobserved: 0.999998132104, detected: 2.66842277751e-07, displaced: 2.66842277751e-07, unrecognised: 8.00526833253e-07, missing: 5.33684555502e-07}
            detected:
              1: {unobserved: 0.00599151927486, detected: 0.293885337619, displaced: 0.000472878834519, unrecognised: 0.685074217099, missing: 0.0145760471723}
              2: {unobserved: 0.000243517471777, detected: 0.305458984749, displaced: 0.000603453235732, unrecognised: 0.692487138072, missing: 0.00120690647146}
              4: {unobserved: 0.030969081647, detected: 0.227669603252, displaced: 0.001203834717, unrecognised: 0.73774981095, missing: 0.002407669434}
              8: {unobserved: 0.0142169465173, detected: 0.282319807728, displaced: 0.00214737281964, unrecognised: 0.697021127296, missing: 0.00429474563928}
              16: {unobserved: 0.0200773200456, detected: 0.31053887745, displaced: 0.00690086394334, unrecognised: 0.648681210674, missing: 0.0138017278867}
              32: {unobserved: 0.0474455373406, detected: 0.301865850843, displaced: 0.00670813001873, unrecognised: 0.63056422176, missing: 0.0134162600375}
            displaced:
              1: {unobserved: 0.0631012559648, detected: 0.124248220535, displaced: 0.00111935333815, unrecognised: 0.808173110147, missing: 0.00335806001446}
              2: {unobserved: 0.0142156156675, detected: 0.130731262438, displaced: 0.00117775912107, unrecognised: 0.85034208541, missing: 0.0035332773632}
              4: {unobserved: 0.00399962054097, detected: 0.132086071828, displaced: 0.00118996461106, unrecognised: 0.859154449187, missing: 0.00356989383319}
              8: {unobserved: 0.00409212912302, detected: 0.132073803665, displaced: 0.00118985408707, unrecognised: 0.859074650864, missing: 0.00356956226121}
              16: {unobserved: 0.000162074793097, detected: 0.132594993665, displaced: 0.00119454949248, unrecognised: 0.862464733572, missing: 0.00358364847744}
              32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
            unrecognised:
              1: {unobserved: 0.05075362319, detected: 0.138821696207, displaced: 3.78191093358e-05, unrecognised: 0.810349042384, missing: 3.78191093358e-05}
              2: {unobserved: 0.0239344044163, detected: 0.110822266325, displaced: 3.55713182669e-05, unrecognised: 0.865172186622, missing: 3.55713182669e-05}
              4: {unobserved: 0.00468918149194, detected: 0.0833664505568, displaced: 6.35823521636e-05, unrecognised: 0.911817203247, missing: 6.35823521636e-05}
              8: {unobserved: 0.00181488644796, detected: 0.0352877158641, displaced: 5.71756428698e-05, unrecognised: 0.962783046402, missing: 5.71756428698e-05}
              16: {unobserved: 0.000818083030797, detected: 0.00354842984092, displaced: 5.72327393697e-05, unrecognised: 0.99551902165, missing: 5.72327393697e-05}
              32: {unobserved: 0.00674918500407, detected: 0.0075477368716, displaced: 0.000121737691477, unrecognised: 0.985459602741, missing: 0.000121737691477}
            missing:
              1: {unobserved: 0.00147684509268, detected: 0.166012131889, displaced: 0.166012131889, unrecognised: 0.500486759239, missing: 0.166012131889}
              2: {unobserved: 0.000246812011518, detected: 0.199950637598, displaced: 0.199950637598, unrecognised: 0.399901275195, missing: 0.199950637598}
              4: {unobserved: 0.00126754965465, detected: 0.199746490069, displaced: 0.199746490069, unrecognised: 0.399492980138, missing: 0.199746490069}
              8: {unobserved: 0.000468000468, detected: 0.199906399906, displaced: 0.199906399906, unrecognised: 0.399812799813, missing: 0.199906399906}
              16: {unobserved: 0.000777831793875, detected: 0.199844433641, displaced: 0.199844433641, unrecognised: 0.399688867282, missing: 0.199844433641}
              32: {unobserved: 0.00309477756286, detected: 0.199381044487, displaced: 0.199381044487, unrecognised: 0.398762088975, missing: 0.199381044487}
        detection:
          success: {effect: 0.0707096774194, pose: 0.0526451612903, held: 0.180129032258, grip: 0.213677419355, still: 0.233806451613, seen: 0.249032258065}
          failure: {effect: 0.295983086681, pose: 0.0126849894292, held: 0.0126849894292, grip: 0.0126849894292, still: 0.0380549682875, seen: 0.627906976744}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        unobserved:
          1: {unobserved: 0.973624787045, detected: 0.0245735123558, displaced: 4.27060077776e-06, unrecognised: 1.51412209393e-05, missing: 0.00178228877709}
          2: {unobserved: 0.992169024815, detected: 0.00607711032755, displaced: 0.000866680347503, unrecognised: 7.47347974199e-06, missing: 0.00087971103013}
          4: {unobserved: 0.980734917285, detected: 0.00582952334716, displaced: 1.09086330258e-06, unrecognised: 0.0116369319201, missing: 0.00179753658403}
          8: {unobserved: 0.980814068052, detected: 0.015501831834, displaced: 0.00131370864286, unrecognised: 2.27006769027e-06, missing: 0.00236812140349}
          16: {unobserved: 0.981599451077, detected: 0.00630547415568, displaced: 0.000511268942269, unrecognised: 0.0020448870559, missing: 0.00953891876946}
          32: {unobserved: 0.999137592443, detected: 3.10766019878e-06, displaced: 0.000107290908842, unrecognised: 9.25181280553e-07, missing: 0.000751083807091}
        detected:
          1: {unobserved: 0.0234836689522, detected: 0.84786725676, displaced: 0.0111116561833, unrecognised: 0.0481388783349, missing: 0.0693985397696}
          2: {unobserved: 0.0108852309885, detected: 0.937234477368, displaced: 0.00583087955481, unrecognised: 0.0145861575438, missing: 0.0314632545448}
          4: {unobserved: 0.00859436818479, detected: 0.968591747923, displaced: 0.00690697647495, unrecognised: 0.00968086735393, missing: 0.00622604006328}
          8: {unobserved: 0.0307286225037, detected: 0.954419119621, displaced: 0.00278351968229, unrecognised: 0.00997401537818, missing: 0.00209472281485}
          16: {unobserved: 0.00657220387431, detected: 0.986310325862, displaced: 0.000366740448822, unrecognised: 0.00674308386129, missing: 7.64595363454e-06}
          32: {unobserved: 0.010969763205, detected: 0.984619262353, displaced: 4.76827165192e-06, unrecognised: 0.00439307251025, missing: 1.31336605149e-05}
        displaced:
          1: {unobserved: 0.0262025119295, detected: 0.151598207593, displaced: 0.785994158504, unrecognised: 7.423871983e-05, missing: 0.0361308832537}
          2: {unobserved: 0.0213234235013, detected: 0.03656872706, displaced: 0.927186841486, unrecognised: 5.99014549006e-05, missing: 0.0148611064981}
          4: {unobserved: 0.00559946875736, detected: 0.0058802563939, displaced: 0.967006444416, unrecognised: 4.41141789592e-05, missing: 0.021469716254}
          8: {unobserved: 0.00736583242143, detected: 0.0147570584089, displaced: 0.959641092612, unrecognised: 3.00437790156e-05, missing: 0.018205972779}
          16: {unobserved: 0.000291734627574, detected: 0.000378509742737, displaced: 0.986144499592, unrecognised: 0.00325237984281, missing: 0.0099328761947}
          32: {unobserved: 0.00048366530361, detected: 0.000634201323345, displaced: 0.998406482381, unrecognised: 4.53000945247e-05, missing: 0.000430350897984}
        unrecognised:
          1: {unobserved: 0.0861275362654, detected: 0.528521895149, displaced: 0.00363581540359, unrecognised: 0.229450836097, missing: 0.152263917085}
          2: {unobserved: 0.0345571632798, detected: 0.320723663693, displaced: 0.0205369400419, unrecognised: 0.579326393778, missing: 0.0448558392074}
          4: {unobserved: 0.0300107615484, detected: 0.167161872796, displaced: 0.000579697073608, unrecognised: 0.795291303699, missing: 0.00695636488329}
          8: {unobserved: 0.0121597392013, detected: 0.0938492768455, displaced: 0.000516347720007, unrecognised: 0.887278463593, missing: 0.00619617264008}
          16: {unobserved: 0.00261786569855, detected: 0.0467986997422, displaced: 0.00096492164417, unrecognised: 0.938039453185, missing: 0.01157905973}
          32: {unobserved: 0.00674918500407, detected: 0.377824819822, displaced: 0.00779020247056, unrecognised: 0.514153363057, missing: 0.0934824296467}
        missing:
          1: {unobserved: 0.0336720681132, detected: 0.363001774411, displaced: 0.0217441256887, unrecognised: 0.0901109196477, missing: 0.491471112139}
          2: {unobserved: 0.00449197860963, detected: 0.215664453255, displaced: 0.0122532501257, unrecognised: 0.0890779725934, missing: 0.678512345417}
          4: {unobserved: 0.0117882117882, detected: 0.16341651609, displaced: 0.0116597095409, unrecognised: 0.0467420281734, missing: 0.766393534407}
          8: {unobserved: 0.000982800982801, detected: 0.0344382199418, displaced: 0.00743654864823, unrecognised: 0.00191511238728, missing: 0.95522731804}
          16: {unobserved: 0.000777831793875, detected: 0.00509149645889, displaced: 0.00035113768682, unrecognised: 0.00150487580066, missing: 0.99227465826}
          32: {unobserved: 0.00309477756286, detected: 0.0220413632656, displaced: 0.00152009401831, unrecognised: 0.00651468864992, missing: 0.966829076503}
      failure:
        unobserved:
          1: {unobserved: 0.973624787045, detected: 0.000205303044741, displaced: 0.000205303044741, unrecognised: 0.000615909134223, missing: 0.0253486977309}
          2: {unobserved: 0.992169024815, detected: 0.0011187107407, displaced: 0.0011187107407, unrecognised: 0.00335613222211, missing: 0.00223742148141}
          4: {unobserved: 0.980734917285, detected: 0.00275215467351, displaced: 0.00275215467351, unrecognised: 0.00825646402054, missing: 0.00550430934703}
          8: {unobserved: 0.980814068052, detected: 0.000149342121025, displaced: 0.000149342121025, unrecognised: 0.0185885634639, missing: 0.00029868424205}
          16: {unobserved: 0.981599451077, detected: 0.000143228747588, displaced: 0.000143228747588, unrecognised: 0.017827633933, missing: 0.000286457495177}
          32: {unobserved: 0.999137592443, detected: 0.00012320107963, displaced: 0.00012320107963, unrecognised: 0.000369603238891, missing: 0.000246402159261}
        detected:
          1: {unobserved: 0.0234836689522, detected: 0.28871366513, displaced: 0.000464557308583, unrecognised: 0.67301856468, missing: 0.0143195439294}
          2: {unobserved: 0.0108852309885, detected: 0.424420940957, displaced: 0.000838469984254, unrecognised: 0.562178418102, missing: 0.00167693996851}
          4: {unobserved: 0.00859436818479, detected: 0.232926444948, displaced: 0.00123163099918, unrecognised: 0.754784293869, missing: 0.00246326199837}
          8: {unobserved: 0.0307286225037, detected: 0.277591005408, displaced: 0.00211140473914, unrecognised: 0.685346157871, missing: 0.00422280947828}
          16: {unobserved: 0.00657220387431, detected: 0.314818667786, displaced: 0.00699597039525, unrecognised: 0.657621217154, missing: 0.0139919407905}
          32: {unobserved: 0.010969763205, detected: 0.313425075041, displaced: 0.00696500166757, unrecognised: 0.654710156752, missing: 0.0139300033351}
        displaced:
          1: {unobserved: 0.0262025119295, detected: 0.129141602361, displaced: 0.0011634378591, unrecognised: 0.840002134273, missing: 0.00349031357731}
          2: {unobserved: 0.0213234235013, detected: 0.12978864993, displaced: 0.00116926711649, unrecognised: 0.844210858103, missing: 0.00350780134946}
          4: {unobserved: 0.00559946875736, detected: 0.131873905577, displaced: 0.0011880532034, unrecognised: 0.857774412852, missing: 0.00356415961019}
          8: {unobserved: 0.00736583242143, detected: 0.131639656632, displaced: 0.00118594285254, unrecognised: 0.856250739536, missing: 0.00355782855763}
          16: {unobserved: 0.000291734627574, detected: 0.132577798634, displaced: 0.00119439458228, unrecognised: 0.86235288841, missing: 0.00358318374685}
          32: {unobserved: 0.00048366530361, detected: 0.132552345462, displaced: 0.00119416527443, unrecognised: 0.862187328137, missing: 0.00358249582328}
        unrecognised:
          1: {unobserved: 0.0861275362654, detected: 0.192146115562, displaced: 5.23462481114e-05, unrecognised: 0.721621655676, missing: 5.23462481114e-05}
          2: {unobserved: 0.0345571632798, detected: 0.155032069962, displaced: 4.97616163709e-05, unrecognised: 0.810311243525, missing: 4.97616163709e-05}
          4: {unobserved: 0.0300107615484, detected: 0.0812455349467, displaced: 6.19647613663e-05, unrecognised: 0.888619773982, missing: 6.19647613663e-05}
          8: {unobserved: 0.0121597392013, detected: 0.0349220059175, displaced: 5.65830938541e-05, unrecognised: 0.952805088694, missing: 5.65830938541e-05}
          16: {unobserved: 0.00261786569855, detected: 0.00354203820951, displaced: 5.71296485405e-05, unrecognised: 0.993725836795, missing: 5.71296485405e-05}
          32: {unobserved: 0.00674918500407, detected: 0.0075477368716, displaced: 0.000121737691477, unrecognised: 0.985459602741, missing: 0.000121737691477}
        missing:
          1: {unobserved: 0.0336720681132, detected: 0.160659429166, displaced: 0.160659429166, unrecognised: 0.484349644387, missing: 0.160659429166}
          2: {unobserved: 0.00449197860963, detected: 0.199101604278, displaced: 0.199101604278, unrecognised: 0.398203208556, missing: 0.199101604278}
          4: {unobserved: 0.0117882117882, detected: 0.197642357642, displaced: 0.197642357642, unrecognised: 0.395284715285, missing: 0.197642357642}
          8: {unobserved: 0.000982800982801, detected: 0.199803439803, displaced: 0.199803439803, unrecognised: 0.399606879607, missing: 0.199803439803}
          16: {unobserved: 0.000777831793875, detected: 0.199844433641, displaced: 0.199844433641, unrecognised: 0.399688867282, missing: 0.199844433641}
          32: {unobserved: 0.00309477756286, detected: 0.199381044487, displaced: 0.199381044487, unrecognised: 0.398762088975, missing: 0.199381044487}
  gripper:
    prior: 0.0826446280992
    onset: 0.0804953560372
    recovery: 0.0217391304348
    tick_onset: 0.122807017544
    evidence_weight: 1
    cpt:
      success: {idle: 0.480786334223, holding: 0.514343118668, weak: 3.3359911705e-05, empty: 0.00310247178857, closed_empty: 0.00170135549696, off_command: 3.3359911705e-05}
      failure: {idle: 0.480786334223, holding: 0.00152039140784, weak: 0.201831959391, empty: 0.263407811408, closed_empty: 0.0372495894921, off_command: 0.0152039140784}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.134328358209, pose: 0.373134328358, held: 0.208955223881, grip: 0.0149253731343, still: 0.149253731343, seen: 0.119402985075}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
    by_action:  # the emissions within these actions
      move-to-loc:
        onset: 0.190677674579
        evidence_weight: 1
        cpt:
          success: {idle: 0.00176976564745, holding: 0.997908982081, weak: 6.24759326222e-08, empty: 0.000317941047004, closed_empty: 3.18627256373e-06, off_command: 6.24759326222e-08}
          failure: {idle: 0.00176976564745, holding: 0.0357401157304, weak: 0.288376027435, empty: 0.668515544271, closed_empty: 0.00397577969421, off_command: 0.00162276722213}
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
              1: {idle: 0.000214190093708, holding: 0.349492773459, weak: 0.00320364698826, empty: 0.640682095482, closed_empty: 0.00320364698826, off_command: 0.00320364698826}
              2: {idle: 0.000182548375319, holding: 0.0152891093229, weak: 0.00305782186459, empty: 0.975354876708, closed_empty: 0.00305782186459, off_command: 0.00305782186459}
              4: {idle: 0.000345467893078, holding: 0.0088474251204, weak: 0.00176948502408, empty: 0.985498651914, closed_empty: 0.00176948502408, off_command: 0.00176948502408}
              8: {idle: 0.000243397833759, holding: 0.0112091469134, weak: 0.00224182938268, empty: 0.981821967105, closed_empty: 0.00224182938268, off_command: 0.00224182938268}
              16: {idle: 0.000157492715962, holding: 0.0561709273755, weak: 0.0112341854751, empty: 0.909969023483, closed_empty: 0.0112341854751, off_command: 0.0112341854751}
              32: {idle: 0.000147378504845, holding: 0.0561714955896, weak: 0.0112342991179, empty: 0.909978228552, closed_empty: 0.0112342991179, off_command: 0.0112342991179}
            closed_empty:
              1: {idle: 0.110294117647, holding: 0.00631993128743, weak: 0.00631993128743, empty: 0.00631993128743, closed_empty: 0.864426157203, off_command: 0.00631993128743}
              2: {idle: 0.143939393939, holding: 0.00738690839362, weak: 0.00738690839362, empty: 0.00738690839362, closed_empty: 0.826512972486, off_command: 0.00738690839362}
              4: {idle: 0.0375, holding: 0.0275, weak: 0.0275, empty: 0.0275, closed_empty: 0.8525, off_command: 0.0275}
              8: {idle: 0.0267857142857, holding: 0.027806122449, weak: 0.027806122449, empty: 0.027806122449, closed_empty: 0.861989795918, off_command: 0.027806122449}
              16: {idle: 0.0170454545455, holding: 0.0280844155844, weak: 0.0280844155844, empty: 0.0280844155844, closed_empty: 0.870616883117, off_command: 0.0280844155844}
              32: {idle: 0.0166666666667, holding: 0.0280952380952, weak: 0.0280952380952, empty: 0.0280952380952, closed_empty: 0.870952380952, off_command: 0.0280952380952}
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
              1: {idle: 0.000214190093708, holding: 5.62956731629e-05, weak: 0.0126808081828, empty: 0.986823523358, closed_empty: 0.000168887019489, off_command: 5.62956731629e-05}
              2: {idle: 0.000182548375319, holding: 4.60615546312e-05, weak: 0.0154251181459, empty: 0.979112442766, closed_empty: 0.00518776760328, off_command: 4.60615546312e-05}
              4: {idle: 0.000345467893078, holding: 0.000165843020076, weak: 0.000995058120458, empty: 0.979649411724, closed_empty: 0.0186783762222, off_command: 0.000165843020076}
              8: {idle: 0.000243397833759, holding: 8.94222502884e-05, weak: 0.00053653350173, empty: 0.998772957413, closed_empty: 0.000268266750865, off_command: 8.94222502884e-05}
              16: {idle: 0.000157492715962, holding: 4.60664478007e-05, weak: 0.000276398686804, empty: 0.999335776358, closed_empty: 0.000138199343402, off_command: 4.60664478007e-05}
              32: {idle: 0.000147378504845, holding: 4.30245285788e-05, weak: 0.000258147171473, empty: 0.999379351681, closed_empty: 0.000129073585737, off_command: 4.30245285788e-05}
            closed_empty:
              1: {idle: 0.110294117647, holding: 0.00656340405014, weak: 0.00656340405014, empty: 0.00656340405014, closed_empty: 0.863452266152, off_command: 0.00656340405014}
              2: {idle: 0.143939393939, holding: 0.00500295159386, weak: 0.00500295159386, empty: 0.00500295159386, closed_empty: 0.836048799685, off_command: 0.00500295159386}
              4: {idle: 0.0375, holding: 0.00397362385321, weak: 0.00397362385321, empty: 0.00397362385321, closed_empty: 0.946605504587, off_command: 0.00397362385321}
              8: {idle: 0.0267857142857, holding: 0.00253148224608, weak: 0.00253148224608, empty: 0.00253148224608, closed_empty: 0.96308835673, off_command: 0.00253148224608}
              16: {idle: 0.0170454545455, holding: 0.0014695333736, weak: 0.0014695333736, empty: 0.0014695333736, closed_empty: 0.97707641196, off_command: 0.0014695333736}
              32: {idle: 0.0166666666667, holding: 0.00143203883495, weak: 0.00143203883495, empty: 0.00143203883495, closed_empty: 0.977605177994, off_command: 0.00143203883495}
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
          success: {idle: 0.567590311742, holding: 0.408871051637, weak: 5.3521783566e-08, empty: 0.0235357999665, closed_empty: 2.72961096187e-06, off_command: 5.3521783566e-08}
          failure: {idle: 0.567590311742, holding: 3.30612800598e-06, weak: 0.177300195237, empty: 0.219837316554, closed_empty: 0.0352358090586, off_command: 3.30612800598e-05}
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
              1: {idle: 0.000137301342121, holding: 0.103293972967, weak: 0.00160164026599, empty: 0.891763804893, closed_empty: 0.00160164026599, off_command: 0.00160164026599}
              2: {idle: 7.42569662316e-05, holding: 0.00416910131483, weak: 0.000833820262966, empty: 0.99325518093, closed_empty: 0.000833820262966, off_command: 0.000833820262966}
              4: {idle: 4.45765023326e-05, holding: 0.00139697579107, weak: 0.000279395158213, empty: 0.997720262232, closed_empty: 0.000279395158213, off_command: 0.000279395158213}
              8: {idle: 2.21270757963e-05, holding: 0.00224188891173, weak: 0.000448377782347, empty: 0.996390850665, closed_empty: 0.000448377782347, off_command: 0.000448377782347}
              16: {idle: 9.26427740952e-06, holding: 0.0561792548159, weak: 0.0112358509632, empty: 0.910103928017, closed_empty: 0.0112358509632, off_command: 0.0112358509632}
              32: {idle: 8.11257824835e-06, holding: 0.0561793195181, weak: 0.0112358639036, empty: 0.910104976193, closed_empty: 0.0112358639036, off_command: 0.0112358639036}
            closed_empty:
              1: {idle: 0.0945378151261, holding: 0.00643185450976, weak: 0.00643185450976, empty: 0.00643185450976, closed_empty: 0.879734766835, off_command: 0.00643185450976}
              2: {idle: 0.107954545455, holding: 0.00769742002963, weak: 0.00769742002963, empty: 0.00769742002963, closed_empty: 0.861255774427, off_command: 0.00769742002963}
              4: {idle: 0.0225, holding: 0.0279285714286, weak: 0.0279285714286, empty: 0.0279285714286, closed_empty: 0.865785714286, off_command: 0.0279285714286}
              8: {idle: 0.0114795918367, holding: 0.0282434402332, weak: 0.0282434402332, empty: 0.0282434402332, closed_empty: 0.87554664723, off_command: 0.0282434402332}
              16: {idle: 0.00464876033058, holding: 0.0284386068477, weak: 0.0284386068477, empty: 0.0284386068477, closed_empty: 0.881596812279, off_command: 0.0284386068477}
              32: {idle: 0.00444444444444, holding: 0.0284444444444, weak: 0.0284444444444, empty: 0.0284444444444, closed_empty: 0.881777777778, off_command: 0.0284444444444}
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
              1: {idle: 0.000137301342121, holding: 4.05343134407e-05, weak: 0.0891280869634, empty: 0.910531940127, closed_empty: 0.000121602940322, off_command: 4.05343134407e-05}
              2: {idle: 7.42569662316e-05, holding: 2.24093503254e-05, weak: 0.0885843158381, empty: 0.881746093865, closed_empty: 0.0295505146297, off_command: 2.24093503254e-05}
              4: {idle: 4.45765023326e-05, holding: 1.80918411845e-05, weak: 0.000108551047107, empty: 0.979591368843, closed_empty: 0.0202193199252, off_command: 1.80918411845e-05}
              8: {idle: 2.21270757963e-05, holding: 5.26009129002e-06, weak: 3.15605477401e-05, empty: 0.99992001192, closed_empty: 1.578027387e-05, off_command: 5.26009129002e-06}
              16: {idle: 9.26427740952e-06, holding: 1.39594669333e-06, weak: 8.37568015996e-06, empty: 0.999975380309, closed_empty: 4.18784007998e-06, off_command: 1.39594669333e-06}
              32: {idle: 8.11257824835e-06, holding: 1.21767053766e-06, weak: 7.30602322598e-06, empty: 0.999978493046, closed_empty: 3.65301161299e-06, off_command: 1.21767053766e-06}
            closed_empty:
              1: {idle: 0.0945378151261, holding: 0.00485913623638, weak: 0.00485913623638, empty: 0.00485913623638, closed_empty: 0.886025639928, off_command: 0.00485913623638}
              2: {idle: 0.107954545455, holding: 0.00293083358297, weak: 0.00293083358297, empty: 0.00293083358297, closed_empty: 0.880322120214, off_command: 0.00293083358297}
              4: {idle: 0.0225, holding: 0.00169185509249, weak: 0.00169185509249, empty: 0.00169185509249, closed_empty: 0.97073257963, off_command: 0.00169185509249}
              8: {idle: 0.0114795918367, holding: 0.000687501018821, weak: 0.000687501018821, empty: 0.000687501018821, closed_empty: 0.985770404088, off_command: 0.000687501018821}
              16: {idle: 0.00464876033058, holding: 0.000231576187346, weak: 0.000231576187346, empty: 0.000231576187346, closed_empty: 0.99442493492, off_command: 0.000231576187346}
              32: {idle: 0.00444444444444, holding: 0.000219898336952, weak: 0.000219898336952, empty: 0.000219898336952, closed_empty: 0.994675962208, off_command: 0.000219898336952}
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
          success: {idle: 0.596473170114, holding: 0.399526894726, weak: 1.60031447631e-08, empty: 1.48829246297e-06, closed_empty: 0.00399841486123, off_command: 1.60031447631e-08}
          failure: {idle: 0.596473170114, holding: 3.5019763826e-05, weak: 0.0737490349196, empty: 0.178817577262, closed_empty: 0.000857984213736, off_command: 0.150067213727}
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
              1: {idle: 0.000198324160841, holding: 0.241066041316, weak: 0.00373788583637, empty: 0.747521977014, closed_empty: 0.00373788583637, off_command: 0.00373788583637}
              2: {idle: 0.000162265222506, holding: 0.0152894194909, weak: 0.00305788389818, empty: 0.975374663592, closed_empty: 0.00305788389818, off_command: 0.00305788389818}
              4: {idle: 0.000345467893078, holding: 0.0088474251204, weak: 0.00176948502408, empty: 0.985498651914, closed_empty: 0.00176948502408, off_command: 0.00176948502408}
              8: {idle: 0.000243397833759, holding: 0.0112091469134, weak: 0.00224182938268, empty: 0.981821967105, closed_empty: 0.00224182938268, off_command: 0.00224182938268}
              16: {idle: 0.000157492715962, holding: 0.0561709273755, weak: 0.0112341854751, empty: 0.909969023483, closed_empty: 0.0112341854751, off_command: 0.0112341854751}
              32: {idle: 0.000147378504845, holding: 0.0561714955896, weak: 0.0112342991179, empty: 0.909978228552, closed_empty: 0.0112342991179, off_command: 0.0112342991179}
            closed_empty:
              1: {idle: 0.135110294118, holding: 0.0014681670527, weak: 0.0014681670527, empty: 0.0014681670527, closed_empty: 0.859017037672, off_command: 0.0014681670527}
              2: {idle: 0.197492163009, holding: 0.00196116001946, weak: 0.00196116001946, empty: 0.00196116001946, closed_empty: 0.794663196913, off_command: 0.00196116001946}
              4: {idle: 0.0375, holding: 0.0275, weak: 0.0275, empty: 0.0275, closed_empty: 0.8525, off_command: 0.0275}
              8: {idle: 0.0267857142857, holding: 0.027806122449, weak: 0.027806122449, empty: 0.027806122449, closed_empty: 0.861989795918, off_command: 0.027806122449}
              16: {idle: 0.0170454545455, holding: 0.0280844155844, weak: 0.0280844155844, empty: 0.0280844155844, closed_empty: 0.870616883117, off_command: 0.0280844155844}
              32: {idle: 0.0166666666667, holding: 0.0280952380952, weak: 0.0280952380952, empty: 0.0280952380952, closed_empty: 0.870952380952, off_command: 0.0280952380952}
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
              1: {idle: 0.000198324160841, holding: 4.82531744043e-05, weak: 0.0108692056503, empty: 0.988691204317, closed_empty: 0.000144759523213, off_command: 4.82531744043e-05}
              2: {idle: 0.000162265222506, holding: 3.94814470026e-05, weak: 0.0132215681703, empty: 0.982090532876, closed_empty: 0.00444667083711, off_command: 3.94814470026e-05}
              4: {idle: 0.000345467893078, holding: 0.000165843020076, weak: 0.000995058120458, empty: 0.979649411724, closed_empty: 0.0186783762222, off_command: 0.000165843020076}
              8: {idle: 0.000243397833759, holding: 8.94222502884e-05, weak: 0.00053653350173, empty: 0.998772957413, closed_empty: 0.000268266750865, off_command: 8.94222502884e-05}
              16: {idle: 0.000157492715962, holding: 4.60664478007e-05, weak: 0.000276398686804, empty: 0.999335776358, closed_empty: 0.000138199343402, off_command: 4.60664478007e-05}
              32: {idle: 0.000147378504845, holding: 4.30245285788e-05, weak: 0.000258147171473, empty: 0.999379351681, closed_empty: 0.000129073585737, off_command: 4.30245285788e-05}
            closed_empty:
              1: {idle: 0.135110294118, holding: 0.00638033389585, weak: 0.00638033389585, empty: 0.00638033389585, closed_empty: 0.839368370299, off_command: 0.00638033389585}
              2: {idle: 0.197492163009, holding: 0.00468998086553, weak: 0.00468998086553, empty: 0.00468998086553, closed_empty: 0.783747913528, off_command: 0.00468998086553}
              4: {idle: 0.0375, holding: 0.00397362385321, weak: 0.00397362385321, empty: 0.00397362385321, closed_empty: 0.946605504587, off_command: 0.00397362385321}
              8: {idle: 0.0267857142857, holding: 0.00253148224608, weak: 0.00253148224608, empty: 0.00253148224608, closed_empty: 0.96308835673, off_command: 0.00253148224608}
              16: {idle: 0.0170454545455, holding: 0.0014695333736, weak: 0.0014695333736, empty: 0.0014695333736, closed_empty: 0.97707641196, off_command: 0.0014695333736}
              32: {idle: 0.0166666666667, holding: 0.00143203883495, weak: 0.00143203883495, empty: 0.00143203883495, closed_empty: 0.977605177994, off_command: 0.00143203883495}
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
          success: {idle: 0.585813996172, holding: 0.413856597411, weak: 6.4061720201e-08, empty: 0.000326011146032, closed_empty: 3.26714773025e-06, off_command: 6.4061720201e-08}
          failure: {idle: 0.585813996172, holding: 0.00121284334942, weak: 0.161004954636, empty: 0.210125110288, closed_empty: 0.0297146620609, off_command: 0.0121284334942}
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
              1: {idle: 0.000411904026362, holding: 0.349423659065, weak: 0.00320301344692, empty: 0.640555396568, closed_empty: 0.00320301344692, off_command: 0.00320301344692}
              2: {idle: 0.000365096750639, holding: 0.0152863178113, weak: 0.00305726356226, empty: 0.975176794751, closed_empty: 0.00305726356226, off_command: 0.00305726356226}
              4: {idle: 0.000345467893078, holding: 0.0088474251204, weak: 0.00176948502408, empty: 0.985498651914, closed_empty: 0.00176948502408, off_command: 0.00176948502408}
              8: {idle: 0.000243397833759, holding: 0.0112091469134, weak: 0.00224182938268, empty: 0.981821967105, closed_empty: 0.00224182938268, off_command: 0.00224182938268}
              16: {idle: 0.000157492715962, holding: 0.0561709273755, weak: 0.0112341854751, empty: 0.909969023483, closed_empty: 0.0112341854751, off_command: 0.0112341854751}
              32: {idle: 0.000147378504845, holding: 0.0561714955896, weak: 0.0112342991179, empty: 0.909978228552, closed_empty: 0.0112342991179, off_command: 0.0112342991179}
            closed_empty:
              1: {idle: 0.110294117647, holding: 0.00631993128743, weak: 0.00631993128743, empty: 0.00631993128743, closed_empty: 0.864426157203, off_command: 0.00631993128743}
              2: {idle: 0.143939393939, holding: 0.00738690839362, weak: 0.00738690839362, empty: 0.00738690839362, closed_empty: 0.826512972486, off_command: 0.00738690839362}
              4: {idle: 0.0375, holding: 0.0275, weak: 0.0275, empty: 0.0275, closed_empty: 0.8525, off_command: 0.0275}
              8: {idle: 0.0267857142857, holding: 0.027806122449, weak: 0.027806122449, empty: 0.027806122449, closed_empty: 0.861989795918, off_command: 0.027806122449}
              16: {idle: 0.0170454545455, holding: 0.0280844155844, weak: 0.0280844155844, empty: 0.0280844155844, closed_empty: 0.870616883117, off_command: 0.0280844155844}
              32: {idle: 0.0166666666667, holding: 0.0280952380952, weak: 0.0280952380952, empty: 0.0280952380952, closed_empty: 0.870952380952, off_command: 0.0280952380952}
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
              1: {idle: 0.000411904026362, holding: 0.000168903875072, weak: 0.0380462213307, empty: 0.960697355268, closed_empty: 0.000506711625217, off_command: 0.000168903875072}
              2: {idle: 0.000365096750639, holding: 0.000138193073891, weak: 0.0462781707822, empty: 0.937516096318, closed_empty: 0.0155642500013, off_command: 0.000138193073891}
              4: {idle: 0.000345467893078, holding: 0.000165843020076, weak: 0.000995058120458, empty: 0.979649411724, closed_empty: 0.0186783762222, off_command: 0.000165843020076}
              8: {idle: 0.000243397833759, holding: 8.94222502884e-05, weak: 0.00053653350173, empty: 0.998772957413, closed_empty: 0.000268266750865, off_command: 8.94222502884e-05}
              16: {idle: 0.000157492715962, holding: 4.60664478007e-05, weak: 0.000276398686804, empty: 0.999335776358, closed_empty: 0.000138199343402, off_command: 4.60664478007e-05}
              32: {idle: 0.000147378504845, holding: 4.30245285788e-05, weak: 0.000258147171473, empty: 0.999379351681, closed_empty: 0.000129073585737, off_command: 4.30245285788e-05}
            closed_empty:
              1: {idle: 0.110294117647, holding: 0.00656340405014, weak: 0.00656340405014, empty: 0.00656340405014, closed_empty: 0.863452266152, off_command: 0.00656340405014}
              2: {idle: 0.143939393939, holding: 0.00500295159386, weak: 0.00500295159386, empty: 0.00500295159386, closed_empty: 0.836048799685, off_command: 0.00500295159386}
              4: {idle: 0.0375, holding: 0.00397362385321, weak: 0.00397362385321, empty: 0.00397362385321, closed_empty: 0.946605504587, off_command: 0.00397362385321}
              8: {idle: 0.0267857142857, holding: 0.00253148224608, weak: 0.00253148224608, empty: 0.00253148224608, closed_empty: 0.96308835673, off_command: 0.00253148224608}
              16: {idle: 0.0170454545455, holding: 0.0014695333736, weak: 0.0014695333736, empty: 0.0014695333736, closed_empty: 0.97707641196, off_command: 0.0014695333736}
              32: {idle: 0.0166666666667, holding: 0.00143203883495, weak: 0.00143203883495, empty: 0.00143203883495, closed_empty: 0.977605177994, off_command: 0.00143203883495}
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
          success: {idle: 0.365747489424, holding: 0.633961200848, weak: 2.87343444899e-08, empty: 0.000289786807849, closed_empty: 1.46545156899e-06, off_command: 2.87343444899e-08}
          failure: {idle: 0.365747489424, holding: 0.0334830730281, weak: 0.338804688246, empty: 0.251522183086, closed_empty: 0.00741573542882, off_command: 0.00302683078727}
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
              1: {idle: 0.000334672021419, holding: 0.430754700952, weak: 0.00280271925842, empty: 0.560502469251, closed_empty: 0.00280271925842, off_command: 0.00280271925842}
              2: {idle: 0.000312940071976, holding: 0.015287115386, weak: 0.00305742307721, empty: 0.97522767531, closed_empty: 0.00305742307721, off_command: 0.00305742307721}
              4: {idle: 0.000345467893078, holding: 0.0088474251204, weak: 0.00176948502408, empty: 0.985498651914, closed_empty: 0.00176948502408, off_command: 0.00176948502408}
              8: {idle: 0.000243397833759, holding: 0.0112091469134, weak: 0.00224182938268, empty: 0.981821967105, closed_empty: 0.00224182938268, off_command: 0.00224182938268}
              16: {idle: 0.000157492715962, holding: 0.0561709273755, weak: 0.0112341854751, empty: 0.909969023483, closed_empty: 0.0112341854751, off_command: 0.0112341854751}
              32: {idle: 0.000147378504845, holding: 0.0561714955896, weak: 0.0112342991179, empty: 0.909978228552, closed_empty: 0.0112342991179, off_command: 0.0112342991179}
            closed_empty:
              1: {idle: 0.110294117647, holding: 0.00631993128743, weak: 0.00631993128743, empty: 0.00631993128743, closed_empty: 0.864426157203, off_command: 0.00631993128743}
              2: {idle: 0.143939393939, holding: 0.00738690839362, weak: 0.00738690839362, empty: 0.00738690839362, closed_empty: 0.826512972486, off_command: 0.00738690839362}
              4: {idle: 0.0375, holding: 0.0275, weak: 0.0275, empty: 0.0275, closed_empty: 0.8525, off_command: 0.0275}
              8: {idle: 0.0267857142857, holding: 0.027806122449, weak: 0.027806122449, empty: 0.027806122449, closed_empty: 0.861989795918, off_command: 0.027806122449}
              16: {idle: 0.0170454545455, holding: 0.0280844155844, weak: 0.0280844155844, empty: 0.0280844155844, closed_empty: 0.870616883117, off_command: 0.0280844155844}
              32: {idle: 0.0166666666667, holding: 0.0280952380952, weak: 0.0280952380952, empty: 0.0280952380952, closed_empty: 0.870952380952, off_command: 0.0280952380952}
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
              1: {idle: 0.000334672021419, holding: 0.000126673556251, weak: 0.0285336861324, empty: 0.970498274065, closed_empty: 0.000380020668752, off_command: 0.000126673556251}
              2: {idle: 0.000312940071976, holding: 0.000103640749981, weak: 0.0347072699997, empty: 0.953099777678, closed_empty: 0.0116727307499, off_command: 0.000103640749981}
              4: {idle: 0.000345467893078, holding: 0.000165843020076, weak: 0.000995058120458, empty: 0.979649411724, closed_empty: 0.0186783762222, off_command: 0.000165843020076}
              8: {idle: 0.000243397833759, holding: 8.94222502884e-05, weak: 0.00053653350173, empty: 0.998772957413, closed_empty: 0.000268266750865, off_command: 8.94222502884e-05}
              16: {idle: 0.000157492715962, holding: 4.60664478007e-05, weak: 0.000276398686804, empty: 0.999335776358, closed_empty: 0.000138199343402, off_command: 4.60664478007e-05}
              32: {idle: 0.000147378504845, holding: 4.30245285788e-05, weak: 0.000258147171473, empty: 0.999379351681, closed_empty: 0.000129073585737, off_command: 4.30245285788e-05}
            closed_empty:
              1: {idle: 0.110294117647, holding: 0.00656340405014, weak: 0.00656340405014, empty: 0.00656340405014, closed_empty: 0.863452266152, off_command: 0.00656340405014}
              2: {idle: 0.143939393939, holding: 0.00500295159386, weak: 0.00500295159386, empty: 0.00500295159386, closed_empty: 0.836048799685, off_command: 0.00500295159386}
              4: {idle: 0.0375, holding: 0.00397362385321, weak: 0.00397362385321, empty: 0.00397362385321, closed_empty: 0.946605504587, off_command: 0.00397362385321}
              8: {idle: 0.0267857142857, holding: 0.00253148224608, weak: 0.00253148224608, empty: 0.00253148224608, closed_empty: 0.96308835673, off_command: 0.00253148224608}
              16: {idle: 0.0170454545455, holding: 0.0014695333736, weak: 0.0014695333736, empty: 0.0014695333736, closed_empty: 0.97707641196, off_command: 0.0014695333736}
              32: {idle: 0.0166666666667, holding: 0.00143203883495, weak: 0.00143203883495, empty: 0.00143203883495, closed_empty: 0.977605177994, off_command: 0.00143203883495}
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
          1: {idle: 0.000446229361892, holding: 0.241006267936, weak: 0.00373695901122, empty: 0.747336625669, closed_empty: 0.00373695901122, off_command: 0.00373695901122}
          2: {idle: 0.000365096750639, holding: 0.0152863178113, weak: 0.00305726356226, empty: 0.975176794751, closed_empty: 0.00305726356226, off_command: 0.00305726356226}
          4: {idle: 0.000345467893078, holding: 0.0088474251204, weak: 0.00176948502408, empty: 0.985498651914, closed_empty: 0.00176948502408, off_command: 0.00176948502408}
          8: {idle: 0.000243397833759, holding: 0.0112091469134, weak: 0.00224182938268, empty: 0.981821967105, closed_empty: 0.00224182938268, off_command: 0.00224182938268}
          16: {idle: 0.000157492715962, holding: 0.0561709273755, weak: 0.0112341854751, empty: 0.909969023483, closed_empty: 0.0112341854751, off_command: 0.0112341854751}
          32: {idle: 0.000147378504845, holding: 0.0561714955896, weak: 0.0112342991179, empty: 0.909978228552, closed_empty: 0.0112342991179, off_command: 0.0112342991179}
        closed_empty:
          1: {idle: 0.110294117647, holding: 0.00631993128743, weak: 0.00631993128743, empty: 0.00631993128743, closed_empty: 0.864426157203, off_command: 0.00631993128743}
          2: {idle: 0.143939393939, holding: 0.00738690839362, weak: 0.00738690839362, empty: 0.00738690839362, closed_empty: 0.826512972486, off_command: 0.00738690839362}
          4: {idle: 0.0375, holding: 0.0275, weak: 0.0275, empty: 0.0275, closed_empty: 0.8525, off_command: 0.0275}
          8: {idle: 0.0267857142857, holding: 0.027806122449, weak: 0.027806122449, empty: 0.027806122449, closed_empty: 0.861989795918, off_command: 0.027806122449}
          16: {idle: 0.0170454545455, holding: 0.0280844155844, weak: 0.0280844155844, empty: 0.0280844155844, closed_empty: 0.870616883117, off_command: 0.0280844155844}
          32: {idle: 0.0166666666667, holding: 0.0280952380952, weak: 0.0280952380952, empty: 0.0280952380952, closed_empty: 0.870952380952, off_command: 0.0280952380952}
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
          1: {idle: 0.000446229361892, holding: 0.000168898075001, weak: 0.0380449148432, empty: 0.96066436542, closed_empty: 0.000506694225003, off_command: 0.000168898075001}
          2: {idle: 0.000365096750639, holding: 0.000138193073891, weak: 0.0462781707822, empty: 0.937516096318, closed_empty: 0.0155642500013, off_command: 0.000138193073891}
          4: {idle: 0.000345467893078, holding: 0.000165843020076, weak: 0.000995058120458, empty: 0.979649411724, closed_empty: 0.0186783762222, off_command: 0.000165843020076}
          8: {idle: 0.000243397833759, holding: 8.94222502884e-05, weak: 0.00053653350173, empty: 0.998772957413, closed_empty: 0.000268266750865, off_command: 8.94222502884e-05}
          16: {idle: 0.000157492715962, holding: 4.60664478007e-05, weak: 0.000276398686804, empty: 0.999335776358, closed_empty: 0.000138199343402, off_command: 4.60664478007e-05}
          32: {idle: 0.000147378504845, holding: 4.30245285788e-05, weak: 0.000258147171473, empty: 0.999379351681, closed_empty: 0.000129073585737, off_command: 4.30245285788e-05}
        closed_empty:
          1: {idle: 0.110294117647, holding: 0.00656340405014, weak: 0.00656340405014, empty: 0.00656340405014, closed_empty: 0.863452266152, off_command: 0.00656340405014}
          2: {idle: 0.143939393939, holding: 0.00500295159386, weak: 0.00500295159386, empty: 0.00500295159386, closed_empty: 0.836048799685, off_command: 0.00500295159386}
          4: {idle: 0.0375, holding: 0.00397362385321, weak: 0.00397362385321, empty: 0.00397362385321, closed_empty: 0.946605504587, off_command: 0.00397362385321}
          8: {idle: 0.0267857142857, holding: 0.00253148224608, weak: 0.00253148224608, empty: 0.00253148224608, closed_empty: 0.96308835673, off_command: 0.00253148224608}
          16: {idle: 0.0170454545455, holding: 0.0014695333736, weak: 0.0014695333736, empty: 0.0014695333736, closed_empty: 0.97707641196, off_command: 0.0014695333736}
          32: {idle: 0.0166666666667, holding: 0.00143203883495, weak: 0.00143203883495, empty: 0.00143203883495, closed_empty: 0.977605177994, off_command: 0.00143203883495}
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
      success: {no_reference: 0.0140752366969, consistent: 0.974853969209, common_shift: 0.000108537197006, partial_shift: 0.0109622568976}
      failure: {no_reference: 0.0140752366969, consistent: 0.00226562565294, common_shift: 0.971198196559, partial_shift: 0.0124609410912}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0338983050847, pose: 0.00847457627119, held: 0.364406779661, grip: 0.127118644068, still: 0.169491525424, seen: 0.296610169492}
      failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
    by_action:  # the emissions within these actions
      move-to-loc:
        onset: 0.267928367928
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.000648833505398, consistent: 0.999337166105, common_shift: 1.37258723676e-07, partial_shift: 1.38631310913e-05}
          failure: {no_reference: 0.000648833505398, consistent: 0.03235410418, common_shift: 0.837434482552, partial_shift: 0.129562579762}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.642324225505, consistent: 0.357432286187, common_shift: 0.000121744153748, partial_shift: 0.000121744153748}
              2: {no_reference: 0.914149908592, consistent: 0.0854938300054, common_shift: 0.000178130701126, partial_shift: 0.000178130701126}
              4: {no_reference: 0.954897197666, consistent: 0.0448561451794, common_shift: 0.000123328577322, partial_shift: 0.000123328577322}
              8: {no_reference: 0.997714808044, consistent: 0.00201634584364, common_shift: 0.000134423056243, partial_shift: 0.000134423056243}
              16: {no_reference: 0.998544753381, consistent: 0.00128404113426, common_shift: 8.56027422839e-05, partial_shift: 8.56027422839e-05}
              32: {no_reference: 0.997015259486, consistent: 0.00263359457128, common_shift: 0.000175572971419, partial_shift: 0.000175572971419}
            consistent:
              1: {no_reference: 5.16919999607e-07, consistent: 0.999406562899, common_shift: 1.22484379174e-08, partial_shift: 0.000592907932455}
              2: {no_reference: 2.81378131668e-05, consistent: 0.999896369072, common_shift: 3.42899579513e-09, partial_shift: 7.54896856992e-05}
              4: {no_reference: 4.60955329921e-08, consistent: 0.999972086921, common_shift: 1.05497933727e-09, partial_shift: 2.78659289571e-05}
              8: {no_reference: 0.00222219219307, consistent: 0.997752578919, common_shift: 1.68172201028e-06, partial_shift: 2.35471660844e-05}
              16: {no_reference: 0.00131779849758, consistent: 0.998678946855, common_shift: 1.23213383495e-10, partial_shift: 3.25452382784e-06}
              32: {no_reference: 4.05112615327e-07, consistent: 0.999999391668, common_shift: 4.59604863176e-11, partial_shift: 2.03173846017e-07}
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
              1: {no_reference: 0.642324225505, consistent: 0.000821928244722, common_shift: 0.352333240904, partial_shift: 0.00452060534597}
              2: {no_reference: 0.914149908592, consistent: 0.000197280945403, common_shift: 0.0845677652626, partial_shift: 0.00108504519971}
              4: {no_reference: 0.954897197666, consistent: 0.00010364489238, common_shift: 0.0444291105336, partial_shift: 0.00057004690809}
              8: {no_reference: 0.997714808044, consistent: 5.25130284824e-06, common_shift: 0.00225105848761, partial_shift: 2.88821656653e-05}
              16: {no_reference: 0.998544753381, consistent: 3.34411325659e-06, common_shift: 0.00143350988266, partial_shift: 1.83926229112e-05}
              32: {no_reference: 0.997015259486, consistent: 6.85884453647e-06, common_shift: 0.00294015802463, partial_shift: 3.77236449506e-05}
            consistent:
              1: {no_reference: 5.16919999607e-07, consistent: 0.290687593397, common_shift: 0.688502435664, partial_shift: 0.0208094540189}
              2: {no_reference: 2.81378131668e-05, consistent: 0.116329724359, common_shift: 0.8582399959, partial_shift: 0.0254021419282}
              4: {no_reference: 4.60955329921e-08, consistent: 0.0158068699607, common_shift: 0.861241121395, partial_shift: 0.122951962549}
              8: {no_reference: 0.00222219219307, consistent: 0.005585008598, common_shift: 0.986607790611, partial_shift: 0.005585008598}
              16: {no_reference: 0.00131779849758, consistent: 0.0818591968445, common_shift: 0.834963807813, partial_shift: 0.0818591968445}
              32: {no_reference: 4.05112615327e-07, consistent: 0.0819671799088, common_shift: 0.83606523507, partial_shift: 0.0819671799088}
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
          success: {no_reference: 0.000210691322786, consistent: 0.998675865203, common_shift: 4.37692629719e-08, partial_shift: 0.00111339970454}
          failure: {no_reference: 0.000210691322786, consistent: 0.018608211764, common_shift: 0.925146616273, partial_shift: 0.0560344806397}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.642324225505, consistent: 0.357432286187, common_shift: 0.000121744153748, partial_shift: 0.000121744153748}
              2: {no_reference: 0.914149908592, consistent: 0.0854938300054, common_shift: 0.000178130701126, partial_shift: 0.000178130701126}
              4: {no_reference: 0.954897197666, consistent: 0.0448561451794, common_shift: 0.000123328577322, partial_shift: 0.000123328577322}
              8: {no_reference: 0.997714808044, consistent: 0.00201634584364, common_shift: 0.000134423056243, partial_shift: 0.000134423056243}
              16: {no_reference: 0.998544753381, consistent: 0.00128404113426, common_shift: 8.56027422839e-05, partial_shift: 8.56027422839e-05}
              32: {no_reference: 0.997015259486, consistent: 0.00263359457128, common_shift: 0.000175572971419, partial_shift: 0.000175572971419}
            consistent:
              1: {no_reference: 1.77076401249e-07, consistent: 0.999807071457, common_shift: 3.9818249464e-09, partial_shift: 0.000192747484397}
              2: {no_reference: 0.00179160952617, consistent: 0.998185012619, common_shift: 1.0618526724e-09, partial_shift: 2.33767928827e-05}
              4: {no_reference: 1.3500040491e-08, consistent: 0.99999199322, common_shift: 3.02607044454e-10, partial_shift: 7.9929777814e-06}
              8: {no_reference: 4.75375235987e-06, consistent: 0.99783641103, common_shift: 3.99136943614e-07, partial_shift: 0.00215843608029}
              16: {no_reference: 3.08772189703e-06, consistent: 0.999996198278, common_shift: 2.70303851434e-11, partial_shift: 7.13973028168e-07}
              32: {no_reference: 0.000405241978855, consistent: 0.999594647961, common_shift: 2.48913976615e-11, partial_shift: 1.10035410868e-07}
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
              1: {no_reference: 0.642324225505, consistent: 0.000821928244722, common_shift: 0.352333240904, partial_shift: 0.00452060534597}
              2: {no_reference: 0.914149908592, consistent: 0.000197280945403, common_shift: 0.0845677652626, partial_shift: 0.00108504519971}
              4: {no_reference: 0.954897197666, consistent: 0.00010364489238, common_shift: 0.0444291105336, partial_shift: 0.00057004690809}
              8: {no_reference: 0.997714808044, consistent: 5.25130284824e-06, common_shift: 0.00225105848761, partial_shift: 2.88821656653e-05}
              16: {no_reference: 0.998544753381, consistent: 3.34411325659e-06, common_shift: 0.00143350988266, partial_shift: 1.83926229112e-05}
              32: {no_reference: 0.997015259486, consistent: 6.85884453647e-06, common_shift: 0.00294015802463, partial_shift: 3.77236449506e-05}
            consistent:
              1: {no_reference: 1.77076401249e-07, consistent: 0.339135847495, common_shift: 0.636586256032, partial_shift: 0.0242777193967}
              2: {no_reference: 0.00179160952617, consistent: 0.0232437841396, common_shift: 0.868519133757, partial_shift: 0.106445472577}
              4: {no_reference: 1.3500040491e-08, consistent: 0.0594841369119, common_shift: 0.816744670042, partial_shift: 0.123771179546}
              8: {no_reference: 4.75375235987e-06, consistent: 0.00808639031389, common_shift: 0.98382246562, partial_shift: 0.00808639031389}
              16: {no_reference: 3.08772189703e-06, consistent: 0.0819669600228, common_shift: 0.836062992233, partial_shift: 0.0819669600228}
              32: {no_reference: 0.000405241978855, consistent: 0.0819339965591, common_shift: 0.835726764903, partial_shift: 0.0819339965591}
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
          success: {no_reference: 0.0348133336249, consistent: 0.884951084009, common_shift: 0.000752213346512, partial_shift: 0.0794833690199}
          failure: {no_reference: 0.0348133336249, consistent: 3.61604393202e-06, common_shift: 0.95957699928, partial_shift: 0.00560605105085}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.811749592371, consistent: 0.188122255888, common_shift: 6.40758703934e-05, partial_shift: 6.40758703934e-05}
              2: {no_reference: 0.935123048798, consistent: 0.0648081313503, common_shift: 3.44099260362e-05, partial_shift: 3.44099260362e-05}
              4: {no_reference: 0.990979439533, consistent: 0.00897122903588, common_shift: 2.46657154645e-05, partial_shift: 2.46657154645e-05}
              8: {no_reference: 0.999746089783, consistent: 0.000224038427071, common_shift: 1.49358951381e-05, partial_shift: 1.49358951381e-05}
              16: {no_reference: 0.999884732941, consistent: 0.000101706228456, common_shift: 6.7804152304e-06, partial_shift: 6.7804152304e-06}
              32: {no_reference: 0.997015259486, consistent: 0.00263359457128, common_shift: 0.000175572971419, partial_shift: 0.000175572971419}
            consistent:
              1: {no_reference: 3.6038788705e-07, consistent: 0.941633355117, common_shift: 8.16562579942e-09, partial_shift: 0.0583662763297}
              2: {no_reference: 1.98169034365e-05, consistent: 0.9801668032, common_shift: 2.3040761706e-09, partial_shift: 0.0198133775922}
              4: {no_reference: 2.8833419814e-08, consistent: 0.993759022792, common_shift: 6.39116118025e-10, partial_shift: 0.00624094773533}
              8: {no_reference: 0.00480104821037, consistent: 0.987965218151, common_shift: 0.00120428335393, partial_shift: 0.0060294502852}
              16: {no_reference: 0.00475854838333, consistent: 0.992379180332, common_shift: 8.96215962342e-11, partial_shift: 0.00286227119465}
              32: {no_reference: 7.73817106879e-07, consistent: 0.999998836946, common_shift: 8.80304706192e-11, partial_shift: 3.89149260928e-07}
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
              1: {no_reference: 0.811749592371, consistent: 0.000432593813011, common_shift: 0.185438547844, partial_shift: 0.00237926597156}
              2: {no_reference: 0.935123048798, consistent: 0.000149085295754, common_shift: 0.06390789678, partial_shift: 0.000819969126648}
              4: {no_reference: 0.990979439533, consistent: 2.0728978476e-05, common_shift: 0.00888582210671, partial_shift: 0.000114009381618}
              8: {no_reference: 0.999746089783, consistent: 5.83478094248e-07, common_shift: 0.000250117609734, partial_shift: 3.20912951837e-06}
              16: {no_reference: 0.999884732941, consistent: 2.64880257948e-07, common_shift: 0.00011354533724, partial_shift: 1.45684141871e-06}
              32: {no_reference: 0.997015259486, consistent: 6.85884453647e-06, common_shift: 0.00294015802463, partial_shift: 3.77236449506e-05}
            consistent:
              1: {no_reference: 3.6038788705e-07, consistent: 0.25870325357, common_shift: 0.704879735971, partial_shift: 0.0364166500708}
              2: {no_reference: 1.98169034365e-05, consistent: 0.0698847899043, common_shift: 0.860210603288, partial_shift: 0.0698847899043}
              4: {no_reference: 2.8833419814e-08, consistent: 0.0474206660764, common_shift: 0.833723411042, partial_shift: 0.118855894048}
              8: {no_reference: 0.00480104821037, consistent: 0.0181182846777, common_shift: 0.958962382434, partial_shift: 0.0181182846777}
              16: {no_reference: 0.00475854838333, consistent: 0.0815771681653, common_shift: 0.832087115286, partial_shift: 0.0815771681653}
              32: {no_reference: 7.73817106879e-07, consistent: 0.0819671496871, common_shift: 0.836064926809, partial_shift: 0.0819671496871}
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
          success: {no_reference: 0.0237474617591, consistent: 0.973427742385, common_shift: 3.40243053611e-08, partial_shift: 0.00282476183173}
          failure: {no_reference: 0.0237474617591, consistent: 0.00224339916869, common_shift: 0.961670443644, partial_shift: 0.0123386954278}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.838952640941, consistent: 0.160876422702, common_shift: 8.54681786797e-05, partial_shift: 8.54681786797e-05}
              2: {no_reference: 0.968781784943, consistent: 0.0310886654565, common_shift: 6.47748004095e-05, partial_shift: 6.47748004095e-05}
              4: {no_reference: 0.989977155037, consistent: 0.00996803226208, common_shift: 2.74063505161e-05, partial_shift: 2.74063505161e-05}
              8: {no_reference: 0.999714351005, consistent: 0.000252043230455, common_shift: 1.68028820303e-05, partial_shift: 1.68028820303e-05}
              16: {no_reference: 0.999892203954, consistent: 9.51141580932e-05, common_shift: 6.34094387288e-06, partial_shift: 6.34094387288e-06}
              32: {no_reference: 0.999756347713, consistent: 0.000214987311941, common_shift: 1.43324874628e-05, partial_shift: 1.43324874628e-05}
            consistent:
              1: {no_reference: 2.29484663503e-07, consistent: 0.99975068986, common_shift: 5.1454631532e-09, partial_shift: 0.000249075509895}
              2: {no_reference: 1.16543345153e-05, consistent: 0.999958706117, common_shift: 1.3462669524e-09, partial_shift: 2.9638201729e-05}
              4: {no_reference: 1.64279507967e-08, consistent: 0.997634686584, common_shift: 3.62843310688e-10, partial_shift: 0.00236529662546}
              8: {no_reference: 0.000608489297742, consistent: 0.99817559602, common_shift: 4.48365959167e-07, partial_shift: 0.0012154663158}
              16: {no_reference: 0.00215516490859, consistent: 0.997844070764, common_shift: 2.89356474608e-11, partial_shift: 7.64298093794e-07}
              32: {no_reference: 9.29004610245e-08, consistent: 0.999828481007, common_shift: 1.05153828238e-11, partial_shift: 0.000171426082384}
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
              1: {no_reference: 0.838952640941, consistent: 0.000370082020052, common_shift: 0.158641825929, partial_shift: 0.00203545111029}
              2: {no_reference: 0.968781784943, consistent: 7.17385256009e-05, common_shift: 0.0307519146409, partial_shift: 0.000394561890805}
              4: {no_reference: 0.989977155037, consistent: 2.30321983067e-05, common_shift: 0.00987313567412, partial_shift: 0.000126677090687}
              8: {no_reference: 0.999714351005, consistent: 6.5641285603e-07, common_shift: 0.000281382310951, partial_shift: 3.61027070816e-06}
              16: {no_reference: 0.999892203954, consistent: 2.47712093081e-07, common_shift: 0.000106185917234, partial_shift: 1.36241651194e-06}
              32: {no_reference: 0.999756347713, consistent: 5.59905676446e-07, common_shift: 0.00024001289997, partial_shift: 3.07948122046e-06}
            consistent:
              1: {no_reference: 2.29484663503e-07, consistent: 0.258703287435, common_shift: 0.704879828242, partial_shift: 0.0364166548379}
              2: {no_reference: 1.16543345153e-05, consistent: 0.069885360355, common_shift: 0.860217624955, partial_shift: 0.069885360355}
              4: {no_reference: 1.64279507967e-08, consistent: 0.0474206666647, common_shift: 0.833723421385, partial_shift: 0.118855895523}
              8: {no_reference: 0.000608489297742, consistent: 0.0181946131101, common_shift: 0.963002284482, partial_shift: 0.0181946131101}
              16: {no_reference: 0.00215516490859, consistent: 0.0817905602534, common_shift: 0.834263714585, partial_shift: 0.0817905602534}
              32: {no_reference: 9.29004610245e-08, consistent: 0.0819672055, common_shift: 0.8360654961, partial_shift: 0.0819672055}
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
          success: {no_reference: 0.00301953688409, consistent: 0.991393165557, common_shift: 6.21273658066e-08, partial_shift: 0.00558723543161}
          failure: {no_reference: 0.00301953688409, consistent: 0.00229103132083, common_shift: 0.98208875953, partial_shift: 0.0126006722646}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.887374446789, consistent: 0.112354382782, common_shift: 0.000135585214465, partial_shift: 0.000135585214465}
              2: {no_reference: 0.795177737152, consistent: 0.204734962186, common_shift: 4.36503311567e-05, partial_shift: 4.36503311567e-05}
              4: {no_reference: 0.741475198564, consistent: 0.258444601754, common_shift: 4.00998410144e-05, partial_shift: 4.00998410144e-05}
              8: {no_reference: 0.997714808044, consistent: 0.00201634584364, common_shift: 0.000134423056243, partial_shift: 0.000134423056243}
              16: {no_reference: 0.998544753381, consistent: 0.00128404113426, common_shift: 8.56027422839e-05, partial_shift: 8.56027422839e-05}
              32: {no_reference: 0.997015259486, consistent: 0.00263359457128, common_shift: 0.000175572971419, partial_shift: 0.000175572971419}
            consistent:
              1: {no_reference: 5.38685052222e-07, consistent: 0.966433001061, common_shift: 1.23830359046e-08, partial_shift: 0.0335664478709}
              2: {no_reference: 2.91025381896e-05, consistent: 0.999895845906, common_shift: 3.40893960073e-09, partial_shift: 7.50481465718e-05}
              4: {no_reference: 4.23354744097e-08, consistent: 0.996916969474, common_shift: 9.42061060707e-10, partial_shift: 0.0030829872488}
              8: {no_reference: 1.40653813881e-05, consistent: 0.995183535448, common_shift: 1.18276397638e-06, partial_shift: 0.00480121640674}
              16: {no_reference: 9.31667906887e-06, consistent: 0.997379840401, common_shift: 8.17490331176e-11, partial_shift: 0.00261084283828}
              32: {no_reference: 1.20302903509e-07, consistent: 0.999999819475, common_shift: 1.36198130827e-11, partial_shift: 6.02080184035e-08}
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
              1: {no_reference: 0.887374446789, consistent: 0.000258810156746, common_shift: 0.110943287192, partial_shift: 0.0014234558621}
              2: {no_reference: 0.795177737152, consistent: 0.000470675441244, common_shift: 0.20176287248, partial_shift: 0.00258871492684}
              4: {no_reference: 0.741475198564, consistent: 0.000594082270631, common_shift: 0.254663266677, partial_shift: 0.00326745248847}
              8: {no_reference: 0.997714808044, consistent: 5.25130284824e-06, common_shift: 0.00225105848761, partial_shift: 2.88821656653e-05}
              16: {no_reference: 0.998544753381, consistent: 3.34411325659e-06, common_shift: 0.00143350988266, partial_shift: 1.83926229112e-05}
              32: {no_reference: 0.997015259486, consistent: 6.85884453647e-06, common_shift: 0.00294015802463, partial_shift: 3.77236449506e-05}
            consistent:
              1: {no_reference: 5.38685052222e-07, consistent: 0.258703207444, common_shift: 0.704879610293, partial_shift: 0.0364166435778}
              2: {no_reference: 2.91025381896e-05, consistent: 0.0698841409668, common_shift: 0.860202615528, partial_shift: 0.0698841409668}
              4: {no_reference: 4.23354744097e-08, consistent: 0.0474206654362, common_shift: 0.833723399785, partial_shift: 0.118855892443}
              8: {no_reference: 1.40653813881e-05, consistent: 0.0182054350083, common_shift: 0.963575064602, partial_shift: 0.0182054350083}
              16: {no_reference: 9.31667906887e-06, consistent: 0.0819664494525, common_shift: 0.836057784416, partial_shift: 0.0819664494525}
              32: {no_reference: 1.20302903509e-07, consistent: 0.0819672032539, common_shift: 0.836065473189, partial_shift: 0.0819672032539}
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
          1: {no_reference: 0.802905281882, consistent: 0.196620169868, common_shift: 0.000237274125314, partial_shift: 0.000237274125314}
          2: {no_reference: 0.914149908592, consistent: 0.0854938300054, common_shift: 0.000178130701126, partial_shift: 0.000178130701126}
          4: {no_reference: 0.954897197666, consistent: 0.0448561451794, common_shift: 0.000123328577322, partial_shift: 0.000123328577322}
          8: {no_reference: 0.997714808044, consistent: 0.00201634584364, common_shift: 0.000134423056243, partial_shift: 0.000134423056243}
          16: {no_reference: 0.998544753381, consistent: 0.00128404113426, common_shift: 8.56027422839e-05, partial_shift: 8.56027422839e-05}
          32: {no_reference: 0.997015259486, consistent: 0.00263359457128, common_shift: 0.000175572971419, partial_shift: 0.000175572971419}
        consistent:
          1: {no_reference: 6.39688499513e-06, consistent: 0.986356435698, common_shift: 2.81714139372e-07, partial_shift: 0.0136368857029}
          2: {no_reference: 0.000636618022898, consistent: 0.996154882383, common_shift: 1.45734238975e-07, partial_shift: 0.00320835386018}
          4: {no_reference: 1.7516302537e-06, consistent: 0.997963958497, common_shift: 7.70134933231e-08, partial_shift: 0.00203421285883}
          8: {no_reference: 0.00110940695698, consistent: 0.996109262691, common_shift: 0.000185399548847, partial_shift: 0.00259593080306}
          16: {no_reference: 0.00134393095568, consistent: 0.998035245036, common_shift: 2.35029561258e-08, partial_shift: 0.000620800505321}
          32: {no_reference: 6.78057239903e-05, consistent: 0.999864369652, common_shift: 1.53393154063e-08, partial_shift: 6.78092848021e-05}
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
          1: {no_reference: 0.802905281882, consistent: 0.000452917774305, common_shift: 0.194150752586, partial_shift: 0.00249104775868}
          2: {no_reference: 0.914149908592, consistent: 0.000197280945403, common_shift: 0.0845677652626, partial_shift: 0.00108504519971}
          4: {no_reference: 0.954897197666, consistent: 0.00010364489238, common_shift: 0.0444291105336, partial_shift: 0.00057004690809}
          8: {no_reference: 0.997714808044, consistent: 5.25130284824e-06, common_shift: 0.00225105848761, partial_shift: 2.88821656653e-05}
          16: {no_reference: 0.998544753381, consistent: 3.34411325659e-06, common_shift: 0.00143350988266, partial_shift: 1.83926229112e-05}
          32: {no_reference: 0.997015259486, consistent: 6.85884453647e-06, common_shift: 0.00294015802463, partial_shift: 3.77236449506e-05}
        consistent:
          1: {no_reference: 6.39688499513e-06, consistent: 0.258701691908, common_shift: 0.704875480965, partial_shift: 0.0364164302417}
          2: {no_reference: 0.000636618022898, consistent: 0.0698416840334, common_shift: 0.85968001391, partial_shift: 0.0698416840334}
          4: {no_reference: 1.7516302537e-06, consistent: 0.0474205843803, common_shift: 0.833721974706, partial_shift: 0.118855689284}
          8: {no_reference: 0.00110940695698, consistent: 0.0181854935579, common_shift: 0.962519605927, partial_shift: 0.0181854935579}
          16: {no_reference: 0.00134393095568, consistent: 0.0818570548397, common_shift: 0.834941959365, partial_shift: 0.0818570548397}
          32: {no_reference: 6.78057239903e-05, consistent: 0.0819616552685, common_shift: 0.836008883739, partial_shift: 0.0819616552685}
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
      success: {no_reference: 0.29487533098, as_expected: 0.649483010904, displaced: 0.00410972959374, gone: 0.0325572195476, all_shifted: 0.0189747089754}
      failure: {no_reference: 0.29487533098, as_expected: 0.193100419193, displaced: 0.203885283031, gone: 0.307625401852, all_shifted: 0.000513564944662}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0408163265306, pose: 0.34693877551, held: 0.183673469388, grip: 0.102040816327, still: 0.0408163265306, seen: 0.285714285714}
      failure: {effect: 0.0232558139535, pose: 0.0232558139535, held: 0.325581395349, grip: 0.0232558139535, still: 0.418604651163, seen: 0.186046511628}
    by_action:  # the emissions within these actions
      move-to-obj:
        onset: 0.045756995716
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.00029402266525, as_expected: 0.974442140852, displaced: 0.000409115581722, gone: 0.0199607713706, all_shifted: 0.00489394953052}
          failure: {no_reference: 0.00029402266525, as_expected: 0.406605378614, displaced: 0.476322528789, gone: 0.116765331752, all_shifted: 1.2738180297e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.996604259374, as_expected: 0.00259056501383, displaced: 7.00152706441e-05, gone: 0.000700152706441, all_shifted: 3.5007635322e-05}
              2: {no_reference: 0.998262521515, as_expected: 0.00132549905062, displaced: 3.58242986654e-05, gone: 0.000358242986654, all_shifted: 1.79121493327e-05}
              4: {no_reference: 0.975633334413, as_expected: 0.0243545991548, displaced: 1.04925500554e-06, gone: 1.04925500554e-05, all_shifted: 5.24627502772e-07}
              8: {no_reference: 0.975016031933, as_expected: 0.0242814695523, displaced: 8.37150416221e-07, gone: 0.000701242789503, all_shifted: 4.18575208111e-07}
              16: {no_reference: 0.991432907171, as_expected: 0.00330232320028, displaced: 3.97222041057e-07, gone: 0.00526417379604, all_shifted: 1.98611020528e-07}
              32: {no_reference: 0.998631705329, as_expected: 1.99990655786e-05, displaced: 0.000447900408607, gone: 0.000900124939501, all_shifted: 2.70257642955e-07}
            as_expected:
              1: {no_reference: 4.43154132463e-05, as_expected: 0.864803419572, displaced: 0.000110492342645, gone: 0.129811411886, all_shifted: 0.00523036078675}
              2: {no_reference: 0.000214747918954, as_expected: 0.958111082677, displaced: 8.93542516108e-06, gone: 0.0400747224625, all_shifted: 0.00159051151635}
              4: {no_reference: 2.80062144773e-05, as_expected: 0.969007958677, displaced: 0.000910709111698, gone: 0.0246038613001, all_shifted: 0.00544946469711}
              8: {no_reference: 0.000149853711287, as_expected: 0.996461041836, displaced: 1.37220547755e-06, gone: 0.00226010929163, all_shifted: 0.00112762295569}
              16: {no_reference: 1.59400384825e-05, as_expected: 0.999982117156, displaced: 9.57575570757e-07, gone: 9.84079753228e-07, all_shifted: 1.14997485927e-09}
              32: {no_reference: 7.00938388041e-08, as_expected: 0.999980289003, displaced: 2.10004536059e-09, gone: 1.96367989185e-05, all_shifted: 2.00458875329e-09}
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
              1: {no_reference: 0.996604259374, as_expected: 2.89189293794e-05, displaced: 5.0608126414e-05, gone: 0.0033089838381, all_shifted: 7.22973234486e-06}
              2: {no_reference: 0.998262521515, as_expected: 1.47967772408e-05, displaced: 0.00166719379338, gone: 5.17887203428e-05, all_shifted: 3.6991943102e-06}
              4: {no_reference: 0.975633334413, as_expected: 0.0119432361387, displaced: 0.000186741842796, gone: 0.0122100101998, all_shifted: 2.66774061137e-05}
              8: {no_reference: 0.975016031933, as_expected: 0.00333319006254, displaced: 0.00666264077468, gone: 0.0149843978798, all_shifted: 3.73935039851e-06}
              16: {no_reference: 0.991432907171, as_expected: 3.75181107655e-05, displaced: 0.00422726924854, gone: 0.00429292594238, all_shifted: 9.37952769136e-06}
              32: {no_reference: 0.998631705329, as_expected: 1.16527206656e-05, displaced: 2.03922611648e-05, gone: 0.00133333650933, all_shifted: 2.91318016641e-06}
            as_expected:
              1: {no_reference: 4.43154132463e-05, as_expected: 0.959519845415, displaced: 0.00683655138585, gone: 0.0332194793755, all_shifted: 0.000379808410325}
              2: {no_reference: 0.000214747918954, as_expected: 0.97383352386, displaced: 0.0135372023583, gone: 0.0122741913009, all_shifted: 0.000140334561939}
              4: {no_reference: 2.80062144773e-05, as_expected: 0.811209519949, displaced: 0.152302673088, gone: 0.0364376545896, all_shifted: 2.21461595742e-05}
              8: {no_reference: 0.000149853711287, as_expected: 0.852426266951, displaced: 0.120538621169, gone: 0.0268750906385, all_shifted: 1.01675303111e-05}
              16: {no_reference: 1.59400384825e-05, as_expected: 0.999196236604, displaced: 0.000506457872502, gone: 0.000253228936251, all_shifted: 2.81365484724e-05}
              32: {no_reference: 7.00938388041e-08, as_expected: 0.982972655993, displaced: 0.0109461046588, gone: 0.00547305232939, all_shifted: 0.000608116925487}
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
          success: {no_reference: 0.402793405158, as_expected: 0.434738313844, displaced: 0.0162037805567, gone: 0.0212177867969, all_shifted: 0.125046713645}
          failure: {no_reference: 0.402793405158, as_expected: 0.127800438866, displaced: 0.145667978914, gone: 0.32373665045, all_shifted: 1.5266129838e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.999646277018, as_expected: 0.000269850522274, displaced: 7.29325735876e-06, gone: 7.29325735876e-05, all_shifted: 3.64662867938e-06}
              2: {no_reference: 0.994410028655, as_expected: 0.00426451422222, displaced: 0.000115257141141, gone: 0.00115257141141, all_shifted: 5.76285705706e-05}
              4: {no_reference: 0.993534101856, as_expected: 0.00646555040792, displaced: 3.02378964134e-08, gone: 3.02378964134e-07, all_shifted: 1.51189482067e-08}
              8: {no_reference: 0.958898576812, as_expected: 0.0410884461553, displaced: 1.54644141363e-08, gone: 1.29538356511e-05, all_shifted: 7.73220706814e-09}
              16: {no_reference: 0.995863711892, as_expected: 0.00403187756179, displaced: 7.87767994568e-09, gone: 0.000104398729319, all_shifted: 3.93883997284e-09}
              32: {no_reference: 0.999979173597, as_expected: 3.04399780495e-07, displaced: 6.81735781742e-06, gone: 1.37005318036e-05, all_shifted: 4.11351054723e-09}
            as_expected:
              1: {no_reference: 0.00840803009911, as_expected: 0.868590008434, displaced: 0.067151925832, gone: 0.0557689650794, all_shifted: 8.10705559949e-05}
              2: {no_reference: 0.0108553929326, as_expected: 0.951750111716, displaced: 0.0116747171482, gone: 0.0140286167367, all_shifted: 0.0116911614668}
              4: {no_reference: 9.09198882602e-05, as_expected: 0.979565259937, displaced: 0.00330722903172, gone: 0.00711496538116, all_shifted: 0.00992162576139}
              8: {no_reference: 0.00211517137772, as_expected: 0.986650087374, displaced: 0.00372894928644, gone: 4.3367966518e-05, all_shifted: 0.00746242399492}
              16: {no_reference: 0.00146050284146, as_expected: 0.995503518368, displaced: 0.00151791839105, gone: 0.00151805449443, all_shifted: 5.90531215239e-09}
              32: {no_reference: 4.78273626773e-07, as_expected: 0.99985577005, displaced: 1.53702216055e-08, gone: 0.000143721634144, all_shifted: 1.46715751689e-08}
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
              1: {no_reference: 0.999646277018, as_expected: 3.01238847702e-06, displaced: 5.27167983479e-06, gone: 0.000344685816469, all_shifted: 7.53097119256e-07}
              2: {no_reference: 0.994410028655, as_expected: 4.1000592156e-07, displaced: 0.00558802381722, gone: 1.43502072546e-06, all_shifted: 1.0250148039e-07}
              4: {no_reference: 0.993534101856, as_expected: 0.00610787424031, displaced: 5.38160930248e-06, gone: 0.00035187349279, all_shifted: 7.68801328925e-07}
              8: {no_reference: 0.958898576812, as_expected: 0.00318374648931, displaced: 0.0126305466896, gone: 0.0252870714588, all_shifted: 5.85499283216e-08}
              16: {no_reference: 0.995863711892, as_expected: 3.79829208234e-07, displaced: 0.00206757431, gone: 0.00206823901112, all_shifted: 9.49573020586e-08}
              32: {no_reference: 0.999979173597, as_expected: 1.77362567208e-07, displaced: 3.10384492615e-07, gone: 2.02943152105e-05, all_shifted: 4.43406418021e-08}
            as_expected:
              1: {no_reference: 0.00840803009911, as_expected: 0.909545884303, displaced: 0.00338784380652, gone: 0.0784700282468, all_shifted: 0.000188213544807}
              2: {no_reference: 0.0108553929326, as_expected: 0.977887317817, displaced: 0.00587214081791, gone: 0.00532427438379, all_shifted: 6.08740482348e-05}
              4: {no_reference: 9.09198882602e-05, as_expected: 0.989433668868, displaced: 0.00921318396481, gone: 0.00124795898409, all_shifted: 1.42682945913e-05}
              8: {no_reference: 0.00211517137772, as_expected: 0.990693043378, displaced: 0.00443099261171, gone: 0.00275393043307, all_shifted: 6.86219966486e-06}
              16: {no_reference: 0.00146050284146, as_expected: 0.99823019483, displaced: 0.000198837211305, gone: 9.94186056525e-05, all_shifted: 1.10465117392e-05}
              32: {no_reference: 4.78273626773e-07, as_expected: 0.995945454864, displaced: 0.00260618583999, gone: 0.00130309292, all_shifted: 0.000144788102222}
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
          success: {no_reference: 0.546369164445, as_expected: 0.450881859716, displaced: 0.00224713644775, gone: 0.000494230910106, all_shifted: 7.60848059397e-06}
          failure: {no_reference: 0.546369164445, as_expected: 0.256161564855, displaced: 0.121460299492, gone: 0.0760003123035, all_shifted: 8.65890412419e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.993617546875, as_expected: 0.00486908795109, displaced: 0.000131596971651, gone: 0.00131596971651, all_shifted: 6.57984858256e-05}
              2: {no_reference: 0.999944132525, as_expected: 4.26205482514e-05, displaced: 1.1519067095e-06, gone: 1.1519067095e-05, all_shifted: 5.75953354748e-07}
              4: {no_reference: 0.999599890549, as_expected: 0.000399911316171, displaced: 1.72291462323e-08, gone: 1.72291462323e-07, all_shifted: 8.61457311613e-09}
              8: {no_reference: 0.999792146688, as_expected: 0.000202008898106, displaced: 6.96464572563e-09, gone: 5.8339666348e-06, all_shifted: 3.48232286282e-09}
              16: {no_reference: 0.999961736968, as_expected: 1.4749098706e-05, displaced: 1.77410469431e-09, gone: 2.35112719787e-05, all_shifted: 8.87052347156e-10}
              32: {no_reference: 0.998300726949, as_expected: 5.65109159998e-08, displaced: 0.000566401185984, gone: 0.00113281459054, all_shifted: 7.63661027024e-10}
            as_expected:
              1: {no_reference: 7.68656725333e-05, as_expected: 0.995834215341, displaced: 0.000192856335762, gone: 0.00385741809662, all_shifted: 3.86445539833e-05}
              2: {no_reference: 0.000314800926649, as_expected: 0.998689548452, displaced: 1.32976403674e-05, gone: 0.000962424748012, all_shifted: 1.99282326875e-05}
              4: {no_reference: 3.73306364739e-05, as_expected: 0.99973597294, displaced: 6.67051753791e-06, gone: 0.000200037231343, all_shifted: 1.99886742647e-05}
              8: {no_reference: 0.0838072915386, as_expected: 0.916166076185, displaced: 1.96856365189e-06, gone: 1.87681407576e-05, all_shifted: 5.89557185498e-06}
              16: {no_reference: 0.0242690771303, as_expected: 0.97572601139, displaced: 2.42078454142e-06, gone: 2.48778804189e-06, all_shifted: 2.90717667342e-09}
              32: {no_reference: 9.3473672985e-08, as_expected: 0.997359314018, displaced: 2.80280560554e-09, gone: 0.00264058703045, all_shifted: 2.67540535075e-09}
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
              1: {no_reference: 0.993617546875, as_expected: 9.07461044284e-07, displaced: 1.5880568275e-06, gone: 0.00637973074194, all_shifted: 2.26865261071e-07}
              2: {no_reference: 0.999944132525, as_expected: 4.75780618675e-07, displaced: 5.3607517472e-05, gone: 1.66523216536e-06, all_shifted: 1.18945154669e-07}
              4: {no_reference: 0.999599890549, as_expected: 0.000196112251867, displaced: 3.06636851882e-06, gone: 0.000200492778322, all_shifted: 4.38052645545e-07}
              8: {no_reference: 0.999792146688, as_expected: 2.77303665769e-05, displaced: 5.54296237494e-05, gone: 0.000124662211979, all_shifted: 3.11094043137e-08}
              16: {no_reference: 0.999961736968, as_expected: 1.67566372334e-07, displaced: 1.88801663624e-05, gone: 1.9173407514e-05, all_shifted: 4.18915930834e-08}
              32: {no_reference: 0.998300726949, as_expected: 9.83330282033e-08, displaced: 1.72082799356e-07, gone: 0.00169897805202, all_shifted: 2.45832570508e-08}
            as_expected:
              1: {no_reference: 7.68656725333e-05, as_expected: 0.945990897318, displaced: 0.00911840874888, gone: 0.0443072499971, all_shifted: 0.000506578263827}
              2: {no_reference: 0.000314800926649, as_expected: 0.907563161528, displaced: 0.0823819674219, gone: 0.00962996777332, all_shifted: 0.000110102350194}
              4: {no_reference: 3.73306364739e-05, as_expected: 0.87215892898, displaced: 0.126180626204, gone: 0.0016047663973, all_shifted: 1.83477822578e-05}
              8: {no_reference: 0.0838072915386, as_expected: 0.750969621923, displaced: 0.058451497794, gone: 0.106760193638, all_shifted: 1.13951060575e-05}
              16: {no_reference: 0.0242690771303, as_expected: 0.974759622898, displaced: 0.000624407124401, gone: 0.0003122035622, all_shifted: 3.46892846889e-05}
              32: {no_reference: 9.3473672985e-08, as_expected: 0.982972633011, displaced: 0.0109461044029, gone: 0.00547305220143, all_shifted: 0.00060811691127}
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
          success: {no_reference: 0.158128217516, as_expected: 0.720566992761, displaced: 0.0043235552164, gone: 0.116967570832, all_shifted: 1.36636746603e-05}
          failure: {no_reference: 0.158128217516, as_expected: 0.118097925154, displaced: 0.455711263551, gone: 0.268011759035, all_shifted: 5.08347440171e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.999626841689, as_expected: 0.000284677474047, displaced: 7.69398578507e-06, gone: 7.69398578507e-05, all_shifted: 3.84699289253e-06}
              2: {no_reference: 0.999897795383, as_expected: 7.79705323894e-05, displaced: 2.1073116862e-06, gone: 2.1073116862e-05, all_shifted: 1.0536558431e-06}
              4: {no_reference: 0.90585444448, as_expected: 0.094145346094, displaced: 1.82109177843e-08, gone: 1.82109177843e-07, all_shifted: 9.10545889213e-09}
              8: {no_reference: 0.900548030363, as_expected: 0.0954797661608, displaced: 1.65684623683e-08, gone: 0.00397217862404, all_shifted: 8.28423118413e-09}
              16: {no_reference: 0.920865391393, as_expected: 0.0284919061482, displaced: 6.27604865151e-09, gone: 0.0506426930443, all_shifted: 3.13802432575e-09}
              32: {no_reference: 0.998631705329, as_expected: 1.99990655786e-05, displaced: 0.000447900408607, gone: 0.000900124939501, all_shifted: 2.70257642955e-07}
            as_expected:
              1: {no_reference: 0.00207204000406, as_expected: 0.68885423601, displaced: 0.00627310006313, gone: 0.302783093644, all_shifted: 1.75302794844e-05}
              2: {no_reference: 0.0413926876703, as_expected: 0.744386271805, displaced: 1.02487743592e-05, gone: 0.214195432638, all_shifted: 1.53591129364e-05}
              4: {no_reference: 0.0160993423191, as_expected: 0.872044347276, displaced: 0.00180855282457, gone: 0.11001845365, all_shifted: 2.93039307353e-05}
              8: {no_reference: 0.0144891999464, as_expected: 0.958761908932, displaced: 4.34639971267e-06, gone: 0.026731527865, all_shifted: 1.30168571343e-05}
              16: {no_reference: 6.949368818e-05, as_expected: 0.992220125624, displaced: 0.00385513010258, gone: 0.00385524557473, all_shifted: 5.01015507988e-09}
              32: {no_reference: 7.01967162583e-08, as_expected: 0.978891491736, displaced: 2.1031351771e-09, gone: 0.0211084339568, all_shifted: 2.00753812359e-09}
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
              1: {no_reference: 0.999626841689, as_expected: 3.17790432741e-06, displaced: 5.56133257297e-06, gone: 0.000363624597593, all_shifted: 7.94476081852e-07}
              2: {no_reference: 0.999897795383, as_expected: 8.70398661223e-07, displaced: 9.807022314e-05, gone: 3.04639531428e-06, all_shifted: 2.17599665306e-07}
              4: {no_reference: 0.90585444448, as_expected: 0.00501145122442, displaced: 7.83579614322e-05, gone: 0.0890445523392, all_shifted: 1.11939944903e-05}
              8: {no_reference: 0.900548030363, as_expected: 0.0475827037343, displaced: 0.00155914763336, gone: 0.0503092432115, all_shifted: 8.75058332171e-07}
              16: {no_reference: 0.920865391393, as_expected: 0.000346556418871, displaced: 0.039047469675, gone: 0.039653943408, all_shifted: 8.66391047177e-05}
              32: {no_reference: 0.998631705329, as_expected: 1.16527206656e-05, displaced: 2.03922611648e-05, gone: 0.00133333650933, all_shifted: 2.91318016641e-06}
            as_expected:
              1: {no_reference: 0.00207204000406, as_expected: 0.944103335473, displaced: 0.00910021453529, gone: 0.0442188425137, all_shifted: 0.000505567474183}
              2: {no_reference: 0.0413926876703, as_expected: 0.751113021223, displaced: 0.0239223303908, gone: 0.183323967839, all_shifted: 0.000247992876747}
              4: {no_reference: 0.0160993423191, as_expected: 0.890868854812, displaced: 0.0818220014936, gone: 0.0110830850931, all_shifted: 0.000126716282429}
              8: {no_reference: 0.0144891999464, as_expected: 0.822343131049, displaced: 0.143214267904, gone: 0.0199038051181, all_shifted: 4.95959822262e-05}
              16: {no_reference: 6.949368818e-05, as_expected: 0.996132757494, displaced: 0.00244140995431, gone: 0.00122070497715, all_shifted: 0.00013563388635}
              32: {no_reference: 7.01967162583e-08, as_expected: 0.982972655891, displaced: 0.0109461046576, gone: 0.00547305232882, all_shifted: 0.000608116925425}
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
          1: {no_reference: 0.996604259374, as_expected: 0.00259056501383, displaced: 7.00152706441e-05, gone: 0.000700152706441, all_shifted: 3.5007635322e-05}
          2: {no_reference: 0.998262521515, as_expected: 0.00132549905062, displaced: 3.58242986654e-05, gone: 0.000358242986654, all_shifted: 1.79121493327e-05}
          4: {no_reference: 0.975633334413, as_expected: 0.0243545991548, displaced: 1.04925500554e-06, gone: 1.04925500554e-05, all_shifted: 5.24627502772e-07}
          8: {no_reference: 0.975016031933, as_expected: 0.0242814695523, displaced: 8.37150416221e-07, gone: 0.000701242789503, all_shifted: 4.18575208111e-07}
          16: {no_reference: 0.991432907171, as_expected: 0.00330232320028, displaced: 3.97222041057e-07, gone: 0.00526417379604, all_shifted: 1.98611020528e-07}
          32: {no_reference: 0.998631705329, as_expected: 1.99990655786e-05, displaced: 0.000447900408607, gone: 0.000900124939501, all_shifted: 2.70257642955e-07}
        as_expected:
          1: {no_reference: 0.00173716419925, as_expected: 0.818343673917, displaced: 0.00848599603222, gone: 0.169732741904, all_shifted: 0.00170042394756}
          2: {no_reference: 0.0138512407726, as_expected: 0.901306408858, displaced: 0.00113313148133, gone: 0.0820110749161, all_shifted: 0.00169814397152}
          4: {no_reference: 0.00317310410028, as_expected: 0.95987471881, displaced: 0.00108731378255, gone: 0.0326066511969, all_shifted: 0.00325821211013}
          8: {no_reference: 0.0273333169388, as_expected: 0.966057318439, displaced: 0.00048854085274, gone: 0.00465771248048, all_shifted: 0.00146311128861}
          16: {no_reference: 0.00544830515331, as_expected: 0.993232908173, displaced: 0.00065000744141, gone: 0.000667998622848, all_shifted: 7.80609111999e-07}
          32: {no_reference: 1.43482088032e-05, as_expected: 0.9919643065, displaced: 8.57658555249e-07, gone: 0.00801966895867, all_shifted: 8.18674075465e-07}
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
          1: {no_reference: 0.996604259374, as_expected: 2.89189293794e-05, displaced: 5.0608126414e-05, gone: 0.0033089838381, all_shifted: 7.22973234486e-06}
          2: {no_reference: 0.998262521515, as_expected: 1.47967772408e-05, displaced: 0.00166719379338, gone: 5.17887203428e-05, all_shifted: 3.6991943102e-06}
          4: {no_reference: 0.975633334413, as_expected: 0.0119432361387, displaced: 0.000186741842796, gone: 0.0122100101998, all_shifted: 2.66774061137e-05}
          8: {no_reference: 0.975016031933, as_expected: 0.00333319006254, displaced: 0.00666264077468, gone: 0.0149843978798, all_shifted: 3.73935039851e-06}
          16: {no_reference: 0.991432907171, as_expected: 3.75181107655e-05, displaced: 0.00422726924854, gone: 0.00429292594238, all_shifted: 9.37952769136e-06}
          32: {no_reference: 0.998631705329, as_expected: 1.16527206656e-05, displaced: 2.03922611648e-05, gone: 0.00133333650933, all_shifted: 2.91318016641e-06}
        as_expected:
          1: {no_reference: 0.00173716419925, as_expected: 0.933632872715, displaced: 0.0109270902436, gone: 0.0530958122734, all_shifted: 0.000607060569087}
          2: {no_reference: 0.0138512407726, as_expected: 0.929402234579, displaced: 0.0296006948266, gone: 0.0268389716962, all_shifted: 0.000306858125603}
          4: {no_reference: 0.00317310410028, as_expected: 0.902572864713, displaced: 0.0828969582736, gone: 0.0112286918645, all_shifted: 0.000128381048928}
          8: {no_reference: 0.0273333169388, as_expected: 0.879172293572, displaced: 0.05760363178, gone: 0.0358015479862, all_shifted: 8.92097228171e-05}
          16: {no_reference: 0.00544830515331, as_expected: 0.990774374823, displaced: 0.00242827715781, gone: 0.0012141385789, all_shifted: 0.000134904286545}
          32: {no_reference: 1.43482088032e-05, as_expected: 0.982958620995, displaced: 0.010945948369, gone: 0.00547297418451, all_shifted: 0.000608108242723}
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
