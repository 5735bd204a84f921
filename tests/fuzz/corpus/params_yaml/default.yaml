# Calibrated by `faultline calibrate` from 240 episodes (pseudocount 1;
# autoregressive emissions, run-length classes from 1, 2, 4, 8, 16, 32 ticks; the no-evidence symbols
# unobserved, idle and no_reference tied across latents;
# per-action tables (emissions, detection, onset) smoothed towards each type's). Samples per estimate:
#   models.vision.cpt.success: 43544
#   models.vision.cpt.failure: 2113
#   models.vision.next.success: 42709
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
#   models.vision.by_action.observe.cpt.success: 4992
#   models.vision.by_action.observe.cpt.failure: 802
#   models.vision.by_action.observe.next.success: 4851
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
#   models.gripper.cpt.success: 29561
#   models.gripper.cpt.failure: 2341
#   models.gripper.next.success: 29003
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
#   models.gripper.by_action.observe.cpt.success: 4229
#   models.gripper.by_action.observe.cpt.failure: 1565
#   models.gripper.by_action.observe.next.success: 4097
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
#   models.localization.cpt.success: 36559
#   models.localization.cpt.failure: 2242
#   models.localization.next.success: 35780
#   models.localization.next.failure: 2179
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
#   models.localization.by_action.observe.cpt.success: 3745
#   models.localization.by_action.observe.cpt.failure: 2049
#   models.localization.by_action.observe.next.success: 3627
#   models.localization.by_action.observe.next.failure: 1991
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
#   models.external.cpt.success: 33370
#   models.external.cpt.failure: 2183
#   models.external.next.success: 32655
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
#   models.external.by_action.observe.cpt.success: 4584
#   models.external.by_action.observe.cpt.failure: 1210
#   models.external.by_action.observe.next.success: 4445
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
  min_grip_force_N: 2
  closed_gap_m: 0.01
  finger_hold_tolerance_m: 0.025
  markers_frame: true

baselines:
  flat_ticks_per_action: 20

probability_maps:  # calibrated probability = sigmoid(slope * logit(score) + intercept), the
                   # scores first conditioned on some model having failed when `conditioned`
  exact: {slope: 0.750574094018, intercept: -1.22245827662}
  paper: {slope: 0.577240276318, intercept: -0.968892675853, conditioned: true}
  flat: {slope: 1.24098921098, intercept: -1.34777769509, conditioned: true}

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
      success: {unobserved: 0.52666038934, detected: 0.403383118801, displaced: 0.0282924008104, unrecognised: 0.0127794177574, missing: 0.0288846732911}
      failure: {unobserved: 0.52666038934, detected: 0.0627726365391, displaced: 0.0005655192481, unrecognised: 0.408304897128, missing: 0.0016965577443}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.032, pose: 0.272, held: 0.264, grip: 0.104, still: 0.208, seen: 0.12}
      failure: {effect: 0.209302325581, pose: 0.0232558139535, held: 0.0232558139535, grip: 0.0232558139535, still: 0.0697674418605, seen: 0.651162790698}
    by_action:  # the emissions within these actions
      move-to-obj:
        onset: 0.269801980198
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.00112340252203, detected: 0.973787400125, displaced: 0.0147045325067, unrecognised: 0.00282374680906, missing: 0.00756091803745}
          failure: {unobserved: 0.00112340252203, detected: 0.11400523406, displaced: 3.12550947705e-05, unrecognised: 0.873692751185, missing: 0.0111473571383}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.996997400896, detected: 3.16931525563e-05, displaced: 6.97249356239e-06, unrecognised: 2.47206589939e-05, missing: 0.00293921279914}
              2: {unobserved: 0.998468170041, detected: 0.000759322187181, displaced: 0.000752894214873, unrecognised: 6.42797230792e-06, missing: 1.31855842214e-05}
              4: {unobserved: 0.986408043552, detected: 0.00181484243701, displaced: 1.09220576076e-06, unrecognised: 0.0117680784908, missing: 7.9433146237e-06}
              8: {unobserved: 0.983510293459, detected: 0.0112506969642, displaced: 0.00130851826368, unrecognised: 2.23865554724e-06, missing: 0.00392825265799}
              16: {unobserved: 0.988228253927, detected: 0.000165199754252, displaced: 0.000490614924616, unrecognised: 0.00196228040573, missing: 0.00915365098818}
              32: {unobserved: 0.99916762831, detected: 1.13600639481e-06, displaced: 0.000103785179736, unrecognised: 8.86084987953e-07, missing: 0.000726564418536}
            detected:
              1: {unobserved: 0.000223555868522, detected: 0.936503982793, displaced: 0.00629972726461, unrecognised: 0.00078255647979, missing: 0.0561901775944}
              2: {unobserved: 0.00179049942265, detected: 0.982508264955, displaced: 0.0051291631647, unrecognised: 0.00182507855666, missing: 0.00874699390061}
              4: {unobserved: 6.85612860715e-05, detected: 0.986756760927, displaced: 0.00936298401708, unrecognised: 0.00378019437548, missing: 3.14993944196e-05}
              8: {unobserved: 0.000177447879266, detected: 0.992290095079, displaced: 0.00482307201549, unrecognised: 0.00270397050062, missing: 5.41452530762e-06}
              16: {unobserved: 2.10927357356e-05, detected: 0.996984201657, displaced: 5.89867399469e-07, unrecognised: 0.00299410259428, missing: 1.31460103032e-08}
              32: {unobserved: 5.12582104759e-05, detected: 0.99681627253, displaced: 1.20216026332e-08, unrecognised: 0.00313242433672, missing: 3.29012282592e-08}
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
              1: {unobserved: 0.00437050838642, detected: 0.679327824412, displaced: 0.0369206297039, unrecognised: 0.00788059246972, missing: 0.271500445028}
              2: {unobserved: 0.00162886975462, detected: 0.332393273478, displaced: 0.00281914145729, unrecognised: 0.0205131046665, missing: 0.642645610643}
              4: {unobserved: 0.00932842514656, detected: 0.285892874653, displaced: 0.0085218685117, unrecognised: 0.034155111014, missing: 0.662101720675}
              8: {unobserved: 0.000580720092915, detected: 0.0251880730223, displaced: 0.00553322793742, unrecognised: 0.00128188584865, missing: 0.967416093099}
              16: {unobserved: 0.000480257967137, detected: 0.00350039729889, displaced: 0.000246259106455, unrecognised: 0.00105539617052, missing: 0.994717689457}
              32: {unobserved: 0.00242172634492, detected: 0.0193194147795, displaced: 0.00135915480861, unrecognised: 0.00582494917974, missing: 0.971074754887}
          failure:
            unobserved:
              1: {unobserved: 0.996997400896, detected: 1.62993356004e-05, displaced: 1.62993356004e-05, unrecognised: 4.88980068011e-05, missing: 0.00292110242626}
              2: {unobserved: 0.998468170041, detected: 0.000218832851226, displaced: 0.000218832851226, unrecognised: 0.000656498553678, missing: 0.000437665702452}
              4: {unobserved: 0.986408043552, detected: 0.00194170806402, displaced: 0.00194170806402, unrecognised: 0.00582512419207, missing: 0.00388341612805}
              8: {unobserved: 0.983510293459, detected: 8.95128691968e-05, displaced: 8.95128691968e-05, unrecognised: 0.0161316550646, missing: 0.000179025738394}
              16: {unobserved: 0.988228253927, detected: 6.39018507568e-05, displaced: 6.39018507568e-05, unrecognised: 0.0115161386697, missing: 0.000127803701514}
              32: {unobserved: 0.99916762831, detected: 0.000118910241379, displaced: 0.000118910241379, unrecognised: 0.000356730724137, missing: 0.000237820482758}
            detected:
              1: {unobserved: 0.000223555868522, detected: 0.190287119165, displaced: 0.000182186680379, unrecognised: 0.726563529469, missing: 0.0827436088167}
              2: {unobserved: 0.00179049942265, detected: 0.459907209179, displaced: 0.000468815249331, unrecognised: 0.53689584565, missing: 0.000937630498662}
              4: {unobserved: 6.85612860715e-05, detected: 0.135682829836, displaced: 0.000386410801349, unrecognised: 0.863089376474, missing: 0.000772821602698}
              8: {unobserved: 0.000177447879266, detected: 0.312337708574, displaced: 0.000972134927606, unrecognised: 0.684568438764, missing: 0.00194426985521}
              16: {unobserved: 2.10927357356e-05, detected: 0.316894724133, displaced: 0.00704210498073, unrecognised: 0.661957868189, missing: 0.0140842099615}
              32: {unobserved: 5.12582104759e-05, detected: 0.316885164652, displaced: 0.00704189254781, unrecognised: 0.661937899494, missing: 0.0140837850956}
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
              1: {unobserved: 0.00437050838642, detected: 0.137368799705, displaced: 0.137368799705, unrecognised: 0.583523092499, missing: 0.137368799705}
              2: {unobserved: 0.00162886975462, detected: 0.199674226049, displaced: 0.199674226049, unrecognised: 0.399348452098, missing: 0.199674226049}
              4: {unobserved: 0.00932842514656, detected: 0.198134314971, displaced: 0.198134314971, unrecognised: 0.396268629941, missing: 0.198134314971}
              8: {unobserved: 0.000580720092915, detected: 0.199883855981, displaced: 0.199883855981, unrecognised: 0.399767711963, missing: 0.199883855981}
              16: {unobserved: 0.000480257967137, detected: 0.199903948407, displaced: 0.199903948407, unrecognised: 0.399807896813, missing: 0.199903948407}
              32: {unobserved: 0.00242172634492, detected: 0.199515654731, displaced: 0.199515654731, unrecognised: 0.399031309462, missing: 0.199515654731}
        detection:
          success: {effect: 0.00331034482759, pose: 0.597103448276, held: 0.0273103448276, grip: 0.0107586206897, still: 0.228413793103, seen: 0.133103448276}
          failure: {effect: 0.0448504983389, pose: 0.00498338870432, held: 0.00498338870432, grip: 0.00498338870432, still: 0.0506644518272, seen: 0.889534883721}
      observe:
        onset: 0.000553901544001
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.364622088886, detected: 0.277711162222, displaced: 0.210255027411, unrecognised: 0.0077917684592, missing: 0.139619953022}
          failure: {unobserved: 0.364622088886, detected: 0.0843334631499, displaced: 2.70015346127e-06, unrecognised: 0.550078718417, missing: 0.000963029393517}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.990666385682, detected: 9.85185341756e-05, displaced: 2.16740775186e-05, unrecognised: 7.6844456657e-05, missing: 0.00913657724922}
              2: {unobserved: 0.99034267005, detected: 0.00482847484233, displaced: 0.00482828946309, unrecognised: 1.85379240036e-07, missing: 3.80265107766e-07}
              4: {unobserved: 0.994673517296, detected: 0.00259909132898, displaced: 1.40660740705e-08, unrecognised: 0.00272727501067, missing: 1.02298720513e-07}
              8: {unobserved: 0.941656362535, detected: 0.0275791668887, displaced: 0.00809534601394, unrecognised: 1.8099008378e-08, missing: 0.0226691064637}
              16: {unobserved: 0.990890005618, detected: 2.46001689817e-06, displaced: 0.00596377206938, unrecognised: 2.92206424816e-05, missing: 0.00311454165338}
              32: {unobserved: 0.999972798311, detected: 3.7124391987e-08, displaced: 3.39167254037e-06, unrecognised: 2.89570257499e-08, missing: 2.37439352461e-05}
            detected:
              1: {unobserved: 0.000554810184654, detected: 0.888012773714, displaced: 0.0905096751364, unrecognised: 0.016100494019, missing: 0.00482224694556}
              2: {unobserved: 0.000461488531606, detected: 0.951609934168, displaced: 0.0460333603578, unrecognised: 0.000600350299669, missing: 0.00129486664272}
              4: {unobserved: 0.00465192501838, detected: 0.967383453815, displaced: 0.0230040456262, unrecognised: 0.00480636841131, missing: 0.000154207129413}
              8: {unobserved: 0.000969773293663, detected: 0.989950780434, displaced: 0.00594145619893, unrecognised: 0.00310814994586, missing: 2.98401273576e-05}
              16: {unobserved: 0.000153597210118, detected: 0.995376657023, displaced: 4.33575909615e-06, unrecognised: 0.0044653133795, missing: 9.66283842801e-08}
              32: {unobserved: 0.00137115713023, detected: 0.998335668353, displaced: 3.40959503538e-07, unrecognised: 0.000291900404928, missing: 9.33152325472e-07}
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
              1: {unobserved: 0.0265696255905, detected: 0.0650559468674, displaced: 0.0955380311362, unrecognised: 0.0569719449565, missing: 0.755864451449}
              2: {unobserved: 0.000622803141474, detected: 0.0156240451803, displaced: 0.0326769557277, unrecognised: 0.0227084530149, missing: 0.928367742936}
              4: {unobserved: 0.000892284144454, detected: 0.0065127082688, displaced: 0.00955203154, unrecognised: 0.00186367355684, missing: 0.98117930249}
              8: {unobserved: 3.13902752927e-05, detected: 0.000699658018533, displaced: 0.00570916921172, unrecognised: 3.56073968841e-05, missing: 0.993524175098}
              16: {unobserved: 2.02640492463e-05, detected: 7.54388490685e-05, displaced: 5.30725571336e-06, unrecognised: 2.27453816287e-05, missing: 0.999876244464}
              32: {unobserved: 0.000515260924452, detected: 0.00229940818778, displaced: 0.000161767410195, unrecognised: 0.000693288900838, missing: 0.996330274577}
          failure:
            unobserved:
              1: {unobserved: 0.990666385682, detected: 8.96636827156e-07, displaced: 8.96636827156e-07, unrecognised: 2.68991048147e-06, missing: 0.00932913113344}
              2: {unobserved: 0.99034267005, detected: 0.00137961856425, displaced: 0.00137961856425, unrecognised: 0.00413885569276, missing: 0.00275923712851}
              4: {unobserved: 0.994673517296, detected: 0.000760926100635, displaced: 0.000760926100635, unrecognised: 0.0022827783019, missing: 0.00152185220127}
              8: {unobserved: 0.941656362535, detected: 2.41235783092e-05, displaced: 2.41235783092e-05, unrecognised: 0.0582471431521, missing: 4.82471566185e-05}
              16: {unobserved: 0.990890005618, detected: 2.7489290342e-06, displaced: 2.7489290342e-06, unrecognised: 0.009098998666, missing: 5.4978580684e-06}
              32: {unobserved: 0.999972798311, detected: 3.88595560062e-06, displaced: 3.88595560062e-06, unrecognised: 1.16578668018e-05, missing: 7.77191120123e-06}
            detected:
              1: {unobserved: 0.000554810184654, detected: 0.313028866151, displaced: 4.00380020825e-05, unrecognised: 0.685142919359, missing: 0.00123336630345}
              2: {unobserved: 0.000461488531606, detected: 0.471348772142, displaced: 0.000140424399872, unrecognised: 0.527768466126, missing: 0.000280848799744}
              4: {unobserved: 0.00465192501838, detected: 0.429834412297, displaced: 0.000513252568287, unrecognised: 0.56397390498, missing: 0.00102650513657}
              8: {unobserved: 0.000969773293663, detected: 0.286119958521, displaced: 0.0021772299074, unrecognised: 0.706378578463, missing: 0.00435445981481}
              16: {unobserved: 0.000153597210118, detected: 0.316852733278, displaced: 0.00704117185063, unrecognised: 0.661870153959, missing: 0.0140823437013}
              32: {unobserved: 0.00137115713023, detected: 0.316466886825, displaced: 0.007032597485, unrecognised: 0.66106416359, missing: 0.01406519497}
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
              1: {unobserved: 0.0265696255905, detected: 0.161927679245, displaced: 0.161927679245, unrecognised: 0.487647336674, missing: 0.161927679245}
              2: {unobserved: 0.000622803141474, detected: 0.199875439372, displaced: 0.199875439372, unrecognised: 0.399750878743, missing: 0.199875439372}
              4: {unobserved: 0.000892284144454, detected: 0.199821543171, displaced: 0.199821543171, unrecognised: 0.399643086342, missing: 0.199821543171}
              8: {unobserved: 3.13902752927e-05, detected: 0.199993721945, displaced: 0.199993721945, unrecognised: 0.39998744389, missing: 0.199993721945}
              16: {unobserved: 2.02640492463e-05, detected: 0.19999594719, displaced: 0.19999594719, unrecognised: 0.39999189438, missing: 0.19999594719}
              32: {unobserved: 0.000515260924452, detected: 0.199896947815, displaced: 0.199896947815, unrecognised: 0.39979389563, missing: 0.199896947815}
      pick-up:
        onset: 0.0701358507944
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.746691728333, detected: 0.242041194264, displaced: 0.00450695531455, unrecognised: 0.00458100706808, missing: 0.00217911502096}
          failure: {unobserved: 0.746691728333, detected: 0.0398026646247, displaced: 9.13976898921e-06, unrecognised: 0.213469047967, missing: 2.74193069676e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.995312076067, detected: 8.75674729387e-07, displaced: 1.92648440465e-07, unrecognised: 6.83026288922e-07, missing: 0.0046861725838}
              2: {unobserved: 0.999956950915, detected: 2.13392652134e-05, displaced: 2.11586196216e-05, unrecognised: 1.80645591791e-07, missing: 3.70555060084e-07}
              4: {unobserved: 0.999838383395, detected: 2.15795771345e-05, displaced: 1.29869888319e-08, unrecognised: 0.000139929589665, missing: 9.44508278682e-08}
              8: {unobserved: 0.999900183374, detected: 6.81034925191e-05, displaced: 7.92081273416e-06, unrecognised: 1.35511837e-08, missing: 2.37787691162e-05}
              16: {unobserved: 0.999961492489, detected: 5.40398280184e-07, displaced: 1.60489016885e-06, unrecognised: 6.41897417643e-06, missing: 2.99432482441e-05}
              32: {unobserved: 0.99748719055, detected: 1.78317708621e-09, displaced: 0.000314100771109, unrecognised: 1.39087812724e-09, missing: 0.00219870550476}
            detected:
              1: {unobserved: 0.0242072071526, detected: 0.968734595817, displaced: 0.000251211426432, unrecognised: 0.00523812014796, missing: 0.00156886545557}
              2: {unobserved: 0.0242857448544, detected: 0.96611383999, displaced: 0.00231374735341, unrecognised: 0.00690608942184, missing: 0.000380578380479}
              4: {unobserved: 0.00129938897128, detected: 0.988757539324, displaced: 0.00494166166126, unrecognised: 0.00496007897237, missing: 4.13310714698e-05}
              8: {unobserved: 0.115050001878, detected: 0.85188393413, displaced: 0.000956855409772, unrecognised: 0.0283292439871, missing: 0.00377996459554}
              16: {unobserved: 0.0409244813602, detected: 0.928611887667, displaced: 4.29070150055e-06, unrecognised: 0.0304592446474, missing: 9.56242134841e-08}
              32: {unobserved: 0.0115177198939, detected: 0.983847143943, displaced: 5.39062447302e-06, unrecognised: 0.00461499225028, missing: 1.47532880314e-05}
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
              1: {unobserved: 0.376151910379, detected: 0.126547908923, displaced: 0.00764531766619, unrecognised: 0.0316823029445, missing: 0.457972560087}
              2: {unobserved: 0.0613147419777, detected: 0.0841826802438, displaced: 0.00506489159949, unrecognised: 0.036854004341, missing: 0.812583681838}
              4: {unobserved: 0.123683098624, detected: 0.0631298147809, displaced: 0.0925909709161, unrecognised: 0.0180651983168, missing: 0.702530917362}
              8: {unobserved: 0.000580720092915, detected: 0.0251880730223, displaced: 0.00553322793742, unrecognised: 0.00128188584865, missing: 0.967416093099}
              16: {unobserved: 0.000480257967137, detected: 0.00350039729889, displaced: 0.000246259106455, unrecognised: 0.00105539617052, missing: 0.994717689457}
              32: {unobserved: 0.00242172634492, detected: 0.0193194147795, displaced: 0.00135915480861, unrecognised: 0.00582494917974, missing: 0.971074754887}
          failure:
            unobserved:
              1: {unobserved: 0.995312076067, detected: 2.54479678452e-05, displaced: 2.54479678452e-05, unrecognised: 7.63439035357e-05, missing: 0.00456068409404}
              2: {unobserved: 0.999956950915, detected: 6.14986935529e-06, displaced: 6.14986935529e-06, unrecognised: 1.84496080659e-05, missing: 1.22997387106e-05}
              4: {unobserved: 0.999838383395, detected: 2.30880863737e-05, displaced: 2.30880863737e-05, unrecognised: 6.9264259121e-05, missing: 4.61761727473e-05}
              8: {unobserved: 0.999900183374, detected: 5.41845455186e-07, displaced: 5.41845455186e-07, unrecognised: 9.76492437324e-05, missing: 1.08369091037e-06}
              16: {unobserved: 0.999961492489, detected: 2.09034513434e-07, displaced: 2.09034513434e-07, unrecognised: 3.76713728157e-05, missing: 4.18069026868e-07}
              32: {unobserved: 0.99748719055, detected: 0.00035897277856, displaced: 0.00035897277856, unrecognised: 0.00107691833568, missing: 0.000717945557121}
            detected:
              1: {unobserved: 0.0242072071526, detected: 0.308623065269, displaced: 0.000210258506664, unrecognised: 0.660482478622, missing: 0.00647699045021}
              2: {unobserved: 0.0242857448544, detected: 0.404421006601, displaced: 0.000412254322742, unrecognised: 0.570056485577, missing: 0.000824508645484}
              4: {unobserved: 0.00129938897128, detected: 0.116885759665, displaced: 0.000618363156381, unrecognised: 0.879959761894, missing: 0.00123672631276}
              8: {unobserved: 0.115050001878, detected: 0.214570344304, displaced: 0.000947947409096, unrecognised: 0.667535811591, missing: 0.00189589481819}
              16: {unobserved: 0.0409244813602, detected: 0.303932382668, displaced: 0.00675405294817, unrecognised: 0.634880977128, missing: 0.0135081058963}
              32: {unobserved: 0.0115177198939, detected: 0.313251426794, displaced: 0.00696114281765, unrecognised: 0.654347424859, missing: 0.0139222856353}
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
              1: {unobserved: 0.376151910379, detected: 0.103775550886, displaced: 0.103775550886, unrecognised: 0.312521436962, missing: 0.103775550886}
              2: {unobserved: 0.0613147419777, detected: 0.187737051604, displaced: 0.187737051604, unrecognised: 0.375474103209, missing: 0.187737051604}
              4: {unobserved: 0.123683098624, detected: 0.175263380275, displaced: 0.175263380275, unrecognised: 0.35052676055, missing: 0.175263380275}
              8: {unobserved: 0.000580720092915, detected: 0.199883855981, displaced: 0.199883855981, unrecognised: 0.399767711963, missing: 0.199883855981}
              16: {unobserved: 0.000480257967137, detected: 0.199903948407, displaced: 0.199903948407, unrecognised: 0.399807896813, missing: 0.199903948407}
              32: {unobserved: 0.00242172634492, detected: 0.199515654731, displaced: 0.199515654731, unrecognised: 0.399031309462, missing: 0.199515654731}
        detection:
          success: {effect: 0.0248333333333, pose: 0.034, held: 0.616333333333, grip: 0.138, still: 0.171833333333, seen: 0.015}
          failure: {effect: 0.125581395349, pose: 0.0139534883721, held: 0.0139534883721, grip: 0.0139534883721, still: 0.141860465116, seen: 0.690697674419}
      put-down:
        onset: 0.00208441896821
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.998487732873, detected: 0.00128876395783, displaced: 9.03910569023e-05, unrecognised: 4.08288107264e-05, missing: 9.22833012497e-05}
          failure: {unobserved: 0.998487732873, detected: 0.000200551554438, displaced: 1.8067707607e-06, unrecognised: 0.00130448848923, missing: 5.42031228211e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.999367873873, detected: 6.67224264343e-06, displaced: 1.46789338155e-06, unrecognised: 5.20434926188e-06, missing: 0.000618781641925}
              2: {unobserved: 0.999823250389, detected: 8.76140985208e-05, displaced: 8.68724094084e-05, unrecognised: 7.41689112452e-07, missing: 1.521413564e-06}
              4: {unobserved: 0.999313537553, detected: 9.16587089398e-05, displaced: 5.51619071091e-08, unrecognised: 0.000594347398524, missing: 4.01177506248e-07}
              8: {unobserved: 0.99957280553, detected: 0.000291468833268, displaced: 3.3899436883e-05, unrecognised: 5.79962577006e-08, missing: 0.000101768203575}
              16: {unobserved: 0.999845515143, detected: 2.16797577758e-06, displaced: 6.43851607108e-06, unrecognised: 2.57517113612e-05, missing: 0.000120126653388}
              32: {unobserved: 0.999994880863, detected: 6.98650919326e-09, displaced: 6.38285238235e-07, unrecognised: 5.44947717074e-09, missing: 4.4684158582e-06}
            detected:
              1: {unobserved: 0.00760089952976, detected: 0.853935878794, displaced: 0.012046394901, unrecognised: 0.0511846882825, missing: 0.0752321384929}
              2: {unobserved: 0.00742996535886, detected: 0.936617809498, displaced: 0.00628870350358, unrecognised: 0.0157319773966, missing: 0.0339315442435}
              4: {unobserved: 0.00745946792458, detected: 0.967794222392, displaced: 0.00749156658714, unrecognised: 0.010501044859, missing: 0.00675369823707}
              8: {unobserved: 0.033360201302, detected: 0.95075896882, displaced: 0.00302336340742, unrecognised: 0.0108333383627, missing: 0.00202412810757}
              16: {unobserved: 0.00708083138644, detected: 0.985247386933, displaced: 0.000395451269002, unrecognised: 0.00726751723372, missing: 8.81317811662e-06}
              32: {unobserved: 0.0115177198939, detected: 0.983847143943, displaced: 5.39062447302e-06, unrecognised: 0.00461499225028, missing: 1.47532880314e-05}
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
              1: {unobserved: 0.0275342028345, detected: 0.359545607338, displaced: 0.0217217369056, unrecognised: 0.0900151804243, missing: 0.501183272498}
              2: {unobserved: 0.00423506136202, detected: 0.196919442529, displaced: 0.0118477533306, unrecognised: 0.0862085879039, missing: 0.700789154874}
              4: {unobserved: 0.0102612676612, detected: 0.143340653864, displaced: 0.0102342666305, unrecognised: 0.0410182945713, missing: 0.795145517274}
              8: {unobserved: 0.000580720092915, detected: 0.0251880730223, displaced: 0.00553322793742, unrecognised: 0.00128188584865, missing: 0.967416093099}
              16: {unobserved: 0.000480257967137, detected: 0.00350039729889, displaced: 0.000246259106455, unrecognised: 0.00105539617052, missing: 0.994717689457}
              32: {unobserved: 0.00242172634492, detected: 0.0193194147795, displaced: 0.00135915480861, unrecognised: 0.00582494917974, missing: 0.971074754887}
          failure:
            unobserved:
              1: {unobserved: 0.999367873873, detected: 3.43143907376e-06, displaced: 3.43143907376e-06, unrecognised: 1.02943172213e-05, missing: 0.000614968931843}
              2: {unobserved: 0.999823250389, detected: 2.52499443722e-05, displaced: 2.52499443722e-05, unrecognised: 7.57498331167e-05, missing: 5.04998887445e-05}
              4: {unobserved: 0.999313537553, detected: 9.80660638396e-05, displaced: 9.80660638396e-05, unrecognised: 0.000294198191519, missing: 0.000196132127679}
              8: {unobserved: 0.99957280553, detected: 2.31898624862e-06, displaced: 2.31898624862e-06, unrecognised: 0.000417918524989, missing: 4.63797249724e-06}
              16: {unobserved: 0.999845515143, detected: 8.38606965311e-07, displaced: 8.38606965311e-07, unrecognised: 0.000151130428737, missing: 1.67721393062e-06}
              32: {unobserved: 0.999994880863, detected: 7.31305297522e-07, displaced: 7.31305297522e-07, unrecognised: 2.19391589257e-06, missing: 1.46261059504e-06}
            detected:
              1: {unobserved: 0.00760089952976, detected: 0.293410461359, displaced: 0.00047240619551, unrecognised: 0.683963811397, missing: 0.0145524215191}
              2: {unobserved: 0.00742996535886, detected: 0.425894645776, displaced: 0.000841891574111, unrecognised: 0.564149714143, missing: 0.00168378314822}
              4: {unobserved: 0.00745946792458, detected: 0.233202634687, displaced: 0.00123371673054, unrecognised: 0.755636747197, missing: 0.00246743346109}
              8: {unobserved: 0.033360201302, detected: 0.276843414458, displaced: 0.00210664004266, unrecognised: 0.683476464112, missing: 0.00421328008533}
              16: {unobserved: 0.00708083138644, detected: 0.314657483011, displaced: 0.00699238851136, unrecognised: 0.657284520068, missing: 0.0139847770227}
              32: {unobserved: 0.0115177198939, detected: 0.313251426794, displaced: 0.00696114281765, unrecognised: 0.654347424859, missing: 0.0139222856353}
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
              1: {unobserved: 0.0275342028345, detected: 0.161767224262, displaced: 0.161767224262, unrecognised: 0.48716412438, missing: 0.161767224262}
              2: {unobserved: 0.00423506136202, detected: 0.199152987728, displaced: 0.199152987728, unrecognised: 0.398305975455, missing: 0.199152987728}
              4: {unobserved: 0.0102612676612, detected: 0.197947746468, displaced: 0.197947746468, unrecognised: 0.395895492936, missing: 0.197947746468}
              8: {unobserved: 0.000580720092915, detected: 0.199883855981, displaced: 0.199883855981, unrecognised: 0.399767711963, missing: 0.199883855981}
              16: {unobserved: 0.000480257967137, detected: 0.199903948407, displaced: 0.199903948407, unrecognised: 0.399807896813, missing: 0.199903948407}
              32: {unobserved: 0.00242172634492, detected: 0.199515654731, displaced: 0.199515654731, unrecognised: 0.399031309462, missing: 0.199515654731}
        detection:
          success: {effect: 0.032, pose: 0.272, held: 0.264, grip: 0.104, still: 0.208, seen: 0.12}
          failure: {effect: 0.604651162791, pose: 0.0116279069767, held: 0.0116279069767, grip: 0.0116279069767, still: 0.0348837209302, seen: 0.325581395349}
      stack:
        onset: 0.0272496276176
        evidence_weight: 1
        cpt:
          success: {unobserved: 0.664634897975, detected: 0.26524784134, displaced: 0.00280522584474, unrecognised: 0.0313955611989, missing: 0.0359164736419}
          failure: {unobserved: 0.664634897975, detected: 0.012580680887, displaced: 0.000113339467451, unrecognised: 0.322331063268, missing: 0.000340018402352}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            unobserved:
              1: {unobserved: 0.999833188939, detected: 1.76073069757e-06, displaced: 3.87360753466e-07, unrecognised: 1.37336994411e-06, missing: 0.000163289599952}
              2: {unobserved: 0.999956128975, detected: 2.17466974848e-05, displaced: 2.15626028125e-05, unrecognised: 1.84094672302e-07, missing: 3.7763009703e-07}
              4: {unobserved: 0.964961494938, detected: 0.0037563635844, displaced: 6.81724952109e-09, unrecognised: 0.03128208508, missing: 4.9579996517e-08}
              8: {unobserved: 0.978110477788, detected: 0.0210600950182, displaced: 5.28808160818e-06, unrecognised: 9.04702177645e-09, missing: 0.000824130065432}
              16: {unobserved: 0.964861353604, detected: 0.000509241993297, displaced: 0.000510069884809, unrecognised: 0.00611085274063, missing: 0.0280084817772}
              32: {unobserved: 0.999998197159, detected: 2.46048601872e-09, displaced: 2.24789213209e-07, unrecognised: 1.9191790946e-09, missing: 1.57367212163e-06}
            detected:
              1: {unobserved: 0.00556570776219, detected: 0.696365634635, displaced: 0.0083156165259, unrecognised: 0.133843896273, missing: 0.155909144804}
              2: {unobserved: 0.000166218464404, detected: 0.840120116384, displaced: 7.14566946103e-05, unrecognised: 0.0479021267732, missing: 0.111740081684}
              4: {unobserved: 0.0309496484234, detected: 0.903192469608, displaced: 0.00179218488677, unrecognised: 0.0329127708464, missing: 0.0311529262351}
              8: {unobserved: 0.0142532441559, detected: 0.970360765569, displaced: 2.09927534724e-05, unrecognised: 0.00979613512231, missing: 0.00556886239973}
              16: {unobserved: 0.0200833038987, detected: 0.964485473984, displaced: 0.00236938988522, unrecognised: 0.0130617800795, missing: 5.21530777134e-08}
              32: {unobserved: 0.0474529421607, detected: 0.942989263909, displaced: 3.66803282531e-08, unrecognised: 0.009557656862, missing: 1.00388266798e-07}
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
              1: {unobserved: 0.0012076404752, detected: 0.357625990149, displaced: 0.00496840308924, unrecognised: 0.123021805454, missing: 0.513176160833}
              2: {unobserved: 0.000232695679232, detected: 0.254121528772, displaced: 0.00598372312736, unrecognised: 0.121065647631, missing: 0.618596404791}
              4: {unobserved: 0.00110336211411, detected: 0.314798555343, displaced: 0.0005811896745, unrecognised: 0.093191131608, missing: 0.59032576126}
              8: {unobserved: 0.000276533377579, detected: 0.257846755553, displaced: 0.00172896933201, unrecognised: 0.00040055124143, missing: 0.739747190496}
              16: {unobserved: 0.000480257967137, detected: 0.00350039729889, displaced: 0.000246259106455, unrecognised: 0.00105539617052, missing: 0.994717689457}
              32: {unobserved: 0.00242172634492, detected: 0.0193194147795, displaced: 0.00135915480861, unrecognised: 0.00582494917974, missing: 0.971074754887}
          failure:
            unobserved:
              1: {unobserved: 0.999833188939, detected: 9.05518644466e-07, displaced: 9.05518644466e-07, unrecognised: 2.7165559334e-06, missing: 0.000162283468125}
              2: {unobserved: 0.999956128975, detected: 6.26728929525e-06, displaced: 6.26728929525e-06, unrecognised: 1.88018678858e-05, missing: 1.25345785905e-05}
              4: {unobserved: 0.964961494938, detected: 0.00500550072309, displaced: 0.00500550072309, unrecognised: 0.0150165021693, missing: 0.0100110014462}
              8: {unobserved: 0.978110477788, detected: 0.000118825276463, displaced: 0.000118825276463, unrecognised: 0.0214142211064, missing: 0.000237650552925}
              16: {unobserved: 0.964861353604, detected: 0.000190746939656, displaced: 0.000190746939656, unrecognised: 0.0343756586373, missing: 0.000381493879311}
              32: {unobserved: 0.999998197159, detected: 2.57548714276e-07, displaced: 2.57548714276e-07, unrecognised: 7.72646142827e-07, missing: 5.15097428551e-07}
            detected:
              1: {unobserved: 0.00556570776219, detected: 0.294012181529, displaced: 0.000473374996469, unrecognised: 0.685366470385, missing: 0.0145822653273}
              2: {unobserved: 0.000166218464404, detected: 0.30578272089, displaced: 0.000604459104567, unrecognised: 0.692237683332, missing: 0.00120891820913}
              4: {unobserved: 0.0309496484234, detected: 0.227683492844, displaced: 0.00120451870009, unrecognised: 0.737753302632, missing: 0.00240903740017}
              8: {unobserved: 0.0142532441559, detected: 0.282315603026, displaced: 0.00214828066316, unrecognised: 0.696986310828, missing: 0.00429656132633}
              16: {unobserved: 0.0200833038987, detected: 0.310536981159, displaced: 0.00690082180353, unrecognised: 0.648677249532, missing: 0.0138016436071}
              32: {unobserved: 0.0474529421607, detected: 0.301863504245, displaced: 0.00670807787211, unrecognised: 0.630559319978, missing: 0.0134161557442}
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
              1: {unobserved: 0.0012076404752, detected: 0.166146581283, displaced: 0.166146581283, unrecognised: 0.500352615674, missing: 0.166146581283}
              2: {unobserved: 0.000232695679232, detected: 0.199953460864, displaced: 0.199953460864, unrecognised: 0.399906921728, missing: 0.199953460864}
              4: {unobserved: 0.00110336211411, detected: 0.199779327577, displaced: 0.199779327577, unrecognised: 0.399558655154, missing: 0.199779327577}
              8: {unobserved: 0.000276533377579, detected: 0.199944693324, displaced: 0.199944693324, unrecognised: 0.399889386649, missing: 0.199944693324}
              16: {unobserved: 0.000480257967137, detected: 0.199903948407, displaced: 0.199903948407, unrecognised: 0.399807896813, missing: 0.199903948407}
              32: {unobserved: 0.00242172634492, detected: 0.199515654731, displaced: 0.199515654731, unrecognised: 0.399031309462, missing: 0.199515654731}
        detection:
          success: {effect: 0.0707096774194, pose: 0.0526451612903, held: 0.180129032258, grip: 0.213677419355, still: 0.233806451613, seen: 0.249032258065}
          failure: {effect: 0.295983086681, pose: 0.0126849894292, held: 0.0126849894292, grip: 0.0126849894292, still: 0.0380549682875, seen: 0.627906976744}
    next:  # P(symbol | previous symbol, the run it ends, latent)
      success:
        unobserved:
          1: {unobserved: 0.996396881075, detected: 3.80317830676e-05, displaced: 8.36699227486e-06, unrecognised: 2.96647907927e-05, missing: 0.00352705535897}
          2: {unobserved: 0.99816180405, detected: 0.000911186624617, displaced: 0.000903473057847, unrecognised: 7.7135667695e-06, missing: 1.58227010657e-05}
          4: {unobserved: 0.986408043552, detected: 0.00181484243701, displaced: 1.09220576076e-06, unrecognised: 0.0117680784908, missing: 7.9433146237e-06}
          8: {unobserved: 0.983510293459, detected: 0.0112506969642, displaced: 0.00130851826368, unrecognised: 2.23865554724e-06, missing: 0.00392825265799}
          16: {unobserved: 0.988228253927, detected: 0.000165199754252, displaced: 0.000490614924616, unrecognised: 0.00196228040573, missing: 0.00915365098818}
          32: {unobserved: 0.99916762831, detected: 1.13600639481e-06, displaced: 0.000103785179736, unrecognised: 8.86084987953e-07, missing: 0.000726564418536}
        detected:
          1: {unobserved: 0.00760089952976, detected: 0.853935878794, displaced: 0.012046394901, unrecognised: 0.0511846882825, missing: 0.0752321384929}
          2: {unobserved: 0.00742996535886, detected: 0.936617809498, displaced: 0.00628870350358, unrecognised: 0.0157319773966, missing: 0.0339315442435}
          4: {unobserved: 0.00745946792458, detected: 0.967794222392, displaced: 0.00749156658714, unrecognised: 0.010501044859, missing: 0.00675369823707}
          8: {unobserved: 0.033360201302, detected: 0.95075896882, displaced: 0.00302336340742, unrecognised: 0.0108333383627, missing: 0.00202412810757}
          16: {unobserved: 0.00708083138644, detected: 0.985247386933, displaced: 0.000395451269002, unrecognised: 0.00726751723372, missing: 8.81317811662e-06}
          32: {unobserved: 0.0115177198939, detected: 0.983847143943, displaced: 5.39062447302e-06, unrecognised: 0.00461499225028, missing: 1.47532880314e-05}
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
          1: {unobserved: 0.0275342028345, detected: 0.359545607338, displaced: 0.0217217369056, unrecognised: 0.0900151804243, missing: 0.501183272498}
          2: {unobserved: 0.00423506136202, detected: 0.196919442529, displaced: 0.0118477533306, unrecognised: 0.0862085879039, missing: 0.700789154874}
          4: {unobserved: 0.0102612676612, detected: 0.143340653864, displaced: 0.0102342666305, unrecognised: 0.0410182945713, missing: 0.795145517274}
          8: {unobserved: 0.000580720092915, detected: 0.0251880730223, displaced: 0.00553322793742, unrecognised: 0.00128188584865, missing: 0.967416093099}
          16: {unobserved: 0.000480257967137, detected: 0.00350039729889, displaced: 0.000246259106455, unrecognised: 0.00105539617052, missing: 0.994717689457}
          32: {unobserved: 0.00242172634492, detected: 0.0193194147795, displaced: 0.00135915480861, unrecognised: 0.00582494917974, missing: 0.971074754887}
      failure:
        unobserved:
          1: {unobserved: 0.996396881075, detected: 1.95592027205e-05, displaced: 1.95592027205e-05, unrecognised: 5.86776081614e-05, missing: 0.00350532291151}
          2: {unobserved: 0.99816180405, detected: 0.000262599421471, displaced: 0.000262599421471, unrecognised: 0.000787798264414, missing: 0.000525198842943}
          4: {unobserved: 0.986408043552, detected: 0.00194170806402, displaced: 0.00194170806402, unrecognised: 0.00582512419207, missing: 0.00388341612805}
          8: {unobserved: 0.983510293459, detected: 8.95128691968e-05, displaced: 8.95128691968e-05, unrecognised: 0.0161316550646, missing: 0.000179025738394}
          16: {unobserved: 0.988228253927, detected: 6.39018507568e-05, displaced: 6.39018507568e-05, unrecognised: 0.0115161386697, missing: 0.000127803701514}
          32: {unobserved: 0.99916762831, detected: 0.000118910241379, displaced: 0.000118910241379, unrecognised: 0.000356730724137, missing: 0.000237820482758}
        detected:
          1: {unobserved: 0.00760089952976, detected: 0.293410461359, displaced: 0.00047240619551, unrecognised: 0.683963811397, missing: 0.0145524215191}
          2: {unobserved: 0.00742996535886, detected: 0.425894645776, displaced: 0.000841891574111, unrecognised: 0.564149714143, missing: 0.00168378314822}
          4: {unobserved: 0.00745946792458, detected: 0.233202634687, displaced: 0.00123371673054, unrecognised: 0.755636747197, missing: 0.00246743346109}
          8: {unobserved: 0.033360201302, detected: 0.276843414458, displaced: 0.00210664004266, unrecognised: 0.683476464112, missing: 0.00421328008533}
          16: {unobserved: 0.00708083138644, detected: 0.314657483011, displaced: 0.00699238851136, unrecognised: 0.657284520068, missing: 0.0139847770227}
          32: {unobserved: 0.0115177198939, detected: 0.313251426794, displaced: 0.00696114281765, unrecognised: 0.654347424859, missing: 0.0139222856353}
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
          1: {unobserved: 0.0275342028345, detected: 0.161767224262, displaced: 0.161767224262, unrecognised: 0.48716412438, missing: 0.161767224262}
          2: {unobserved: 0.00423506136202, detected: 0.199152987728, displaced: 0.199152987728, unrecognised: 0.398305975455, missing: 0.199152987728}
          4: {unobserved: 0.0102612676612, detected: 0.197947746468, displaced: 0.197947746468, unrecognised: 0.395895492936, missing: 0.197947746468}
          8: {unobserved: 0.000580720092915, detected: 0.199883855981, displaced: 0.199883855981, unrecognised: 0.399767711963, missing: 0.199883855981}
          16: {unobserved: 0.000480257967137, detected: 0.199903948407, displaced: 0.199903948407, unrecognised: 0.399807896813, missing: 0.199903948407}
          32: {unobserved: 0.00242172634492, detected: 0.199515654731, displaced: 0.199515654731, unrecognised: 0.399031309462, missing: 0.199515654731}
  gripper:
    prior: 0.0826446280992
    onset: 0.0804953560372
    recovery: 0.0217391304348
    tick_onset: 0.122807017544
    evidence_weight: 1
    cpt:
      success: {idle: 0.49818261578, holding: 0.496996661882, weak: 3.30186461521e-05, empty: 0.00307073409215, closed_empty: 0.00168395095376, off_command: 3.30186461521e-05}
      failure: {idle: 0.49818261578, holding: 0.122843912906, weak: 0.0276398804038, empty: 0.275784584473, closed_empty: 0.0509802238559, off_command: 0.0245687825812}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.134328358209, pose: 0.373134328358, held: 0.208955223881, grip: 0.0149253731343, still: 0.149253731343, seen: 0.119402985075}
      failure: {effect: 0.04, pose: 0.02, held: 0.6, grip: 0.3, still: 0.02, seen: 0.02}
    by_action:  # the emissions within these actions
      move-to-loc:
        onset: 0.190677674579
        evidence_weight: 1
        cpt:
          success: {idle: 0.00183380103968, holding: 0.997845050121, weak: 6.18348670671e-08, empty: 0.000317871591824, closed_empty: 3.15357822042e-06, off_command: 6.18348670671e-08}
          failure: {idle: 0.00183380103968, holding: 0.280449048786, weak: 0.0385972622815, empty: 0.671041768228, closed_empty: 0.00545108887987, off_command: 0.00262703078548}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.933077050179, holding: 0.0588138335337, weak: 8.74632836933e-07, empty: 8.74632836933e-07, closed_empty: 0.00810649238837, off_command: 8.74632836933e-07}
              2: {idle: 0.99649034823, holding: 0.00181853603682, weak: 7.23978996082e-07, empty: 7.23978996082e-07, closed_empty: 0.00168894379652, off_command: 7.23978996082e-07}
              4: {idle: 0.998773051951, holding: 5.0619530064e-05, weak: 2.5309765032e-07, empty: 2.5309765032e-07, closed_empty: 0.00117556922564, off_command: 2.5309765032e-07}
              8: {idle: 0.999367785847, holding: 0.000564476922342, weak: 2.82238461171e-06, empty: 2.82238461171e-06, closed_empty: 5.92700768459e-05, off_command: 2.82238461171e-06}
              16: {idle: 0.997919617926, holding: 0.00207614479658, weak: 1.76553210485e-07, empty: 1.76553210485e-07, closed_empty: 3.70761742019e-06, off_command: 1.76553210485e-07}
              32: {idle: 0.930101513006, holding: 0.0647634111846, weak: 1.70724066448e-07, empty: 1.70724066448e-07, closed_empty: 0.00513456363727, off_command: 1.70724066448e-07}
            holding:
              1: {idle: 0.000784770520302, holding: 0.999214771321, weak: 5.72698565189e-08, empty: 2.86349282595e-07, closed_empty: 5.72698565189e-08, off_command: 5.72698565189e-08}
              2: {idle: 0.000570684608058, holding: 0.999429186929, weak: 1.60579069208e-08, empty: 8.02895346041e-08, closed_empty: 1.60579069208e-08, off_command: 1.60579069208e-08}
              4: {idle: 0.000158329031623, holding: 0.996485406551, weak: 4.87580176684e-09, empty: 0.00335624978967, closed_empty: 4.87580176684e-09, off_command: 4.87580176684e-09}
              8: {idle: 6.76283759637e-05, holding: 0.999927983718, weak: 1.77792720471e-09, empty: 4.38257238198e-06, closed_empty: 1.77792720471e-09, off_command: 1.77792720471e-09}
              16: {idle: 0.000168066341581, holding: 0.999831928504, weak: 6.4424977859e-10, empty: 3.22124889295e-09, closed_empty: 6.4424977859e-10, off_command: 6.4424977859e-10}
              32: {idle: 0.000154581488883, holding: 0.99984308678, weak: 4.73161760678e-10, empty: 2.33031199608e-06, closed_empty: 4.73161760678e-10, off_command: 4.73161760678e-10}
            weak:
              1: {idle: 0.0174165457184, holding: 0.973144239627, weak: 6.46521551705e-05, empty: 0.00601265043086, closed_empty: 0.0032972599137, off_command: 6.46521551705e-05}
              2: {idle: 0.0181132075472, holding: 0.972454270299, weak: 6.4606316124e-05, empty: 0.00600838739953, closed_empty: 0.00329492212232, off_command: 6.4606316124e-05}
              4: {idle: 0.019688269073, holding: 0.970894339644, weak: 6.45026800189e-05, empty: 0.00599874924176, closed_empty: 0.00328963668096, off_command: 6.45026800189e-05}
              8: {idle: 0.0266370699223, holding: 0.964012292639, weak: 6.4045461908e-05, empty: 0.00595622795744, closed_empty: 0.00326631855731, off_command: 6.4045461908e-05}
              16: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
              32: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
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
              1: {idle: 0.211764705882, holding: 0.780663090345, weak: 5.18644094037e-05, empty: 0.00482339007455, closed_empty: 0.00264508487959, off_command: 5.18644094037e-05}
              2: {idle: 0.0840336134454, holding: 0.907167130571, weak: 6.02688765992e-05, empty: 0.00560500552373, closed_empty: 0.00307371270656, off_command: 6.02688765992e-05}
              4: {idle: 0.0735294117647, holding: 0.917570423353, weak: 6.09600334409e-05, empty: 0.00566928311001, closed_empty: 0.00310896170549, off_command: 6.09600334409e-05}
              8: {idle: 0.0588235294118, holding: 0.932135033247, weak: 6.19276530194e-05, empty: 0.0057592717308, closed_empty: 0.00315831030399, off_command: 6.19276530194e-05}
              16: {idle: 0.0420168067227, holding: 0.948780301698, weak: 6.30335039661e-05, empty: 0.00586211586885, closed_empty: 0.00321470870227, off_command: 6.30335039661e-05}
              32: {idle: 0.12091503268, holding: 0.870640013693, weak: 5.78421481327e-05, empty: 0.00537931977634, closed_empty: 0.00294994955477, off_command: 5.78421481327e-05}
          failure:
            idle:
              1: {idle: 0.933077050179, holding: 0.0161538154739, weak: 0.00230768792485, empty: 0.0369230067975, closed_empty: 0.00230768792485, off_command: 0.00923075169939}
              2: {idle: 0.99649034823, holding: 7.48318194727e-05, weak: 1.06902599247e-05, empty: 0.000171044158795, closed_empty: 1.06902599247e-05, off_command: 0.00324239527221}
              4: {idle: 0.998773051951, holding: 0.000296159873814, weak: 4.23085534019e-05, empty: 0.000676936854431, closed_empty: 4.23085534019e-05, off_command: 0.000169234213608}
              8: {idle: 0.999367785847, holding: 7.05138152513e-06, weak: 1.00734021788e-06, empty: 1.6117443486e-05, closed_empty: 1.00734021788e-06, off_command: 0.000607030647578}
              16: {idle: 0.997919617926, holding: 6.00911825173e-06, weak: 8.58445464533e-07, empty: 0.0020692222826, closed_empty: 8.58445464533e-07, off_command: 3.43378185813e-06}
              32: {idle: 0.930101513006, holding: 0.0321469929878, weak: 1.7831483414e-05, empty: 0.0376445051058, closed_empty: 1.7831483414e-05, off_command: 7.13259336562e-05}
            holding:
              1: {idle: 0.000784770520302, holding: 0.846184706528, weak: 0.0919417302552, empty: 0.0586699242855, closed_empty: 0.00120943420552, off_command: 0.00120943420552}
              2: {idle: 0.000570684608058, holding: 0.799193810483, weak: 0.0268664688728, empty: 0.172662213871, closed_empty: 0.000353411082715, off_command: 0.000353411082715}
              4: {idle: 0.000158329031623, holding: 0.633847639047, weak: 0.0738499602634, empty: 0.291601443425, closed_empty: 0.000271314116329, off_command: 0.000271314116329}
              8: {idle: 6.76283759637e-05, holding: 0.558746740568, weak: 0.00880744302566, empty: 0.431953837489, closed_empty: 0.000212175270715, off_command: 0.000212175270715}
              16: {idle: 0.000168066341581, holding: 0.989851999856, weak: 0.00303737115736, empty: 0.00607474231472, closed_empty: 0.000433910165337, off_command: 0.000433910165337}
              32: {idle: 0.000154581488883, holding: 0.972010888057, weak: 0.008471378834, empty: 0.016942757668, closed_empty: 0.00121019697629, off_command: 0.00121019697629}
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
          success: {idle: 0.673609747053, holding: 0.303423400475, weak: 5.16876274978e-08, empty: 0.0229641130277, closed_empty: 2.63606900239e-06, off_command: 5.16876274978e-08}
          failure: {idle: 0.673609747053, holding: 0.0809561145702, weak: 0.019849583454, empty: 0.183796517923, closed_empty: 0.041713326981, off_command: 7.47100191098e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.99367657167, holding: 0.00555721261735, weak: 8.2642472781e-08, empty: 8.2642472781e-08, closed_empty: 0.000765967784728, off_command: 8.2642472781e-08}
              2: {idle: 0.999825967681, holding: 9.01753406687e-05, weak: 3.58997849297e-08, empty: 3.58997849297e-08, closed_empty: 8.37492791663e-05, off_command: 3.58997849297e-08}
              4: {idle: 0.999968806406, holding: 1.28693720502e-06, weak: 6.43468602511e-09, empty: 6.43468602511e-09, closed_empty: 2.98873531944e-05, off_command: 6.43468602511e-09}
              8: {idle: 0.999991388684, holding: 7.68867544621e-06, weak: 3.84433772311e-08, empty: 3.84433772311e-08, closed_empty: 8.07310921852e-07, off_command: 3.84433772311e-08}
              16: {idle: 0.999980076149, holding: 1.98832701988e-05, weak: 1.69085277401e-09, empty: 1.69085277401e-09, closed_empty: 3.55079082541e-08, off_command: 1.69085277401e-09}
              32: {idle: 0.999054360943, holding: 0.000876167907797, weak: 2.30968297336e-09, empty: 2.30968297336e-09, closed_empty: 6.94642205719e-05, off_command: 2.30968297336e-09}
            holding:
              1: {idle: 0.00148069909491, holding: 0.998518136996, weak: 1.45488656015e-07, empty: 7.27443280075e-07, closed_empty: 1.45488656015e-07, off_command: 1.45488656015e-07}
              2: {idle: 0.00121270479212, holding: 0.998786968437, weak: 4.08464202395e-08, empty: 2.04232101198e-07, closed_empty: 4.08464202395e-08, off_command: 4.08464202395e-08}
              4: {idle: 0.000311710281007, holding: 0.999660614077, weak: 1.1213839638e-08, empty: 2.76420000568e-05, closed_empty: 1.1213839638e-08, off_command: 1.1213839638e-08}
              8: {idle: 0.000103010109084, holding: 0.999889112867, weak: 3.19167602701e-09, empty: 7.86744877473e-06, closed_empty: 3.19167602701e-09, off_command: 3.19167602701e-09}
              16: {idle: 0.000323204503039, holding: 0.999676784424, weak: 1.3840646915e-09, empty: 6.92032345751e-09, closed_empty: 1.3840646915e-09, off_command: 1.3840646915e-09}
              32: {idle: 0.000608109362877, holding: 0.99938208354, weak: 1.99008480099e-09, empty: 9.80112695142e-06, closed_empty: 1.99008480099e-09, off_command: 1.99008480099e-09}
            weak:
              1: {idle: 0.0102915951973, holding: 0.980200744117, weak: 6.51209636007e-05, empty: 0.00605624961486, closed_empty: 0.00332116914363, off_command: 6.51209636007e-05}
              2: {idle: 0.00905660377358, holding: 0.981423871562, weak: 6.52022237285e-05, empty: 0.00606380680675, closed_empty: 0.00332531341016, off_command: 6.52022237285e-05}
              4: {idle: 0.0102721403859, holding: 0.980220012035, weak: 6.51222436909e-05, empty: 0.00605636866325, closed_empty: 0.00332123442824, off_command: 6.51222436909e-05}
              8: {idle: 0.0188026375922, holding: 0.971771463282, weak: 6.45609529154e-05, empty: 0.00600416862113, closed_empty: 0.00329260859868, off_command: 6.45609529154e-05}
              16: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
              32: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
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
              1: {idle: 0.211764705882, holding: 0.780663090345, weak: 5.18644094037e-05, empty: 0.00482339007455, closed_empty: 0.00264508487959, off_command: 5.18644094037e-05}
              2: {idle: 0.0840336134454, holding: 0.907167130571, weak: 6.02688765992e-05, empty: 0.00560500552373, closed_empty: 0.00307371270656, off_command: 6.02688765992e-05}
              4: {idle: 0.0735294117647, holding: 0.917570423353, weak: 6.09600334409e-05, empty: 0.00566928311001, closed_empty: 0.00310896170549, off_command: 6.09600334409e-05}
              8: {idle: 0.0588235294118, holding: 0.932135033247, weak: 6.19276530194e-05, empty: 0.0057592717308, closed_empty: 0.00315831030399, off_command: 6.19276530194e-05}
              16: {idle: 0.0420168067227, holding: 0.948780301698, weak: 6.30335039661e-05, empty: 0.00586211586885, closed_empty: 0.00321470870227, off_command: 6.30335039661e-05}
              32: {idle: 0.12091503268, holding: 0.870640013693, weak: 5.78421481327e-05, empty: 0.00537931977634, closed_empty: 0.00294994955477, off_command: 5.78421481327e-05}
          failure:
            idle:
              1: {idle: 0.99367657167, holding: 0.00152634476919, weak: 0.000218049252741, empty: 0.00348878804386, closed_empty: 0.000218049252741, off_command: 0.000872197010966}
              2: {idle: 0.999825967681, holding: 3.71066873418e-06, weak: 5.30095533455e-07, empty: 8.48152853527e-06, closed_empty: 5.30095533455e-07, off_command: 0.000160779930853}
              4: {idle: 0.999968806406, holding: 7.52948831732e-06, weak: 1.07564118819e-06, empty: 1.7210259011e-05, closed_empty: 1.07564118819e-06, off_command: 4.30256475275e-06}
              8: {idle: 0.999991388684, holding: 9.60460593672e-08, weak: 1.37208656239e-08, empty: 2.19533849982e-07, closed_empty: 1.37208656239e-08, off_command: 8.26829485928e-06}
              16: {idle: 0.999980076149, holding: 5.75494166171e-08, weak: 8.22134523101e-09, empty: 1.98169731774e-05, closed_empty: 8.22134523101e-09, off_command: 3.28853809241e-08}
              32: {idle: 0.999054360943, holding: 0.000434908586081, weak: 2.41237656109e-07, empty: 0.0005092830454, closed_empty: 2.41237656109e-07, off_command: 9.64950624435e-07}
            holding:
              1: {idle: 0.00148069909491, holding: 0.816286031992, weak: 0.159434725679, empty: 0.0218958133945, closed_empty: 0.00045136491992, off_command: 0.00045136491992}
              2: {idle: 0.00121270479212, holding: 0.858873072845, weak: 0.118918813815, empty: 0.020501517748, closed_empty: 0.000246945399794, off_command: 0.000246945399794}
              4: {idle: 0.000311710281007, holding: 0.971416809495, weak: 0.00600127208085, empty: 0.0219810614468, closed_empty: 0.000144573348324, off_command: 0.000144573348324}
              8: {idle: 0.000103010109084, holding: 0.98614081835, weak: 0.00215828845967, empty: 0.0114938947983, closed_empty: 5.19941414186e-05, off_command: 5.19941414186e-05}
              16: {idle: 0.000323204503039, holding: 0.997953110954, weak: 0.00052459964345, empty: 0.0010491992869, closed_empty: 7.49428062071e-05, off_command: 7.49428062071e-05}
              32: {idle: 0.000608109362877, holding: 0.992528817593, weak: 0.00208876136115, empty: 0.00417752272229, closed_empty: 0.000298394480164, off_command: 0.000298394480164}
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
          success: {idle: 0.596489520002, holding: 0.399510648086, weak: 1.58391214249e-08, empty: 1.47303829252e-06, closed_empty: 0.00399832719478, off_command: 1.58391214249e-08}
          failure: {idle: 0.596489520002, holding: 0.0719982513011, weak: 0.00063724704492, empty: 0.179273414935, closed_empty: 0.00117536677174, off_command: 0.150426199945}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.872441224914, holding: 0.112097168539, weak: 2.0041070145e-08, empty: 2.0041070145e-08, closed_empty: 0.0154615464245, off_command: 2.0041070145e-08}
              2: {idle: 0.993209562899, holding: 0.00339650288711, weak: 1.45947342018e-08, empty: 1.45947342018e-08, closed_empty: 0.00339389042968, off_command: 1.45947342018e-08}
              4: {idle: 0.99766814424, holding: 3.5281367608e-07, weak: 1.7640683804e-09, empty: 1.7640683804e-09, closed_empty: 0.00233149765405, off_command: 1.7640683804e-09}
              8: {idle: 0.998800008028, holding: 0.00107142140395, weak: 5.35710701974e-06, empty: 5.35710701974e-06, closed_empty: 0.000112499247414, off_command: 5.35710701974e-06}
              16: {idle: 0.995986143425, holding: 0.00401383621613, weak: 8.48273438202e-10, empty: 8.48273438202e-10, closed_empty: 1.78137422022e-08, off_command: 8.48273438202e-10}
              32: {idle: 0.837722124282, holding: 0.15035915461, weak: 9.36923704665e-10, empty: 9.36923704665e-10, closed_empty: 0.0119187182969, off_command: 9.36923704665e-10}
            holding:
              1: {idle: 0.0141865301937, holding: 0.98581325951, weak: 2.62870182403e-08, empty: 1.31435091201e-07, closed_empty: 2.62870182403e-08, off_command: 2.62870182403e-08}
              2: {idle: 0.0201159256122, holding: 0.979884017506, weak: 7.11025896282e-09, empty: 3.55512948141e-08, closed_empty: 7.11025896282e-09, off_command: 7.11025896282e-09}
              4: {idle: 0.00941238136844, holding: 0.990582775537, weak: 1.96236400663e-09, empty: 4.83720721303e-06, closed_empty: 1.96236400663e-09, off_command: 1.96236400663e-09}
              8: {idle: 0.00360136653754, holding: 0.99639722335, weak: 5.71360909647e-10, empty: 1.40839880066e-06, closed_empty: 5.71360909647e-10, off_command: 5.71360909647e-10}
              16: {idle: 0.00381343874987, holding: 0.996186559391, weak: 2.32441590307e-10, empty: 1.16220795154e-09, closed_empty: 2.32441590307e-10, off_command: 2.32441590307e-10}
              32: {idle: 0.0176351715234, holding: 0.981835096042, weak: 1.07494852393e-07, empty: 0.000529409949969, closed_empty: 1.07494852393e-07, off_command: 1.07494852393e-07}
            weak:
              1: {idle: 0.0188679245283, holding: 0.971706803527, weak: 6.4556657157e-05, empty: 0.0060037691156, closed_empty: 0.00329238951501, off_command: 6.4556657157e-05}
              2: {idle: 0.0181132075472, holding: 0.972454270299, weak: 6.4606316124e-05, empty: 0.00600838739953, closed_empty: 0.00329492212232, off_command: 6.4606316124e-05}
              4: {idle: 0.019688269073, holding: 0.970894339644, weak: 6.45026800189e-05, empty: 0.00599874924176, closed_empty: 0.00328963668096, off_command: 6.45026800189e-05}
              8: {idle: 0.0266370699223, holding: 0.964012292639, weak: 6.4045461908e-05, empty: 0.00595622795744, closed_empty: 0.00326631855731, off_command: 6.4045461908e-05}
              16: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
              32: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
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
              1: {idle: 0.302745098039, holding: 0.690556703797, weak: 4.58780696118e-05, empty: 0.0042666604739, closed_empty: 0.0023397815502, off_command: 4.58780696118e-05}
              2: {idle: 0.0720288115246, holding: 0.919056608036, weak: 6.10587701326e-05, empty: 0.00567846562233, closed_empty: 0.00311399727676, off_command: 6.10587701326e-05}
              4: {idle: 0.0551470588235, holding: 0.935776185721, weak: 6.2169557914e-05, empty: 0.005781768886, closed_empty: 0.00317064745361, off_command: 6.2169557914e-05}
              8: {idle: 0.0352941176471, holding: 0.955438409079, weak: 6.34758443448e-05, empty: 0.00590325352407, closed_empty: 0.00323726806159, off_command: 6.34758443448e-05}
              16: {idle: 0.0180072028812, holding: 0.972559256628, weak: 6.4613291033e-05, empty: 0.00600903606606, closed_empty: 0.00329527784268, off_command: 6.4613291033e-05}
              32: {idle: 0.136165577342, holding: 0.855535973802, weak: 5.68386907921e-05, empty: 0.00528599824366, closed_empty: 0.0028987732304, off_command: 5.68386907921e-05}
          failure:
            idle:
              1: {idle: 0.872441224914, holding: 0.0307900491587, weak: 0.00439857845125, empty: 0.07037725522, closed_empty: 0.00439857845125, off_command: 0.017594313805}
              2: {idle: 0.993209562899, holding: 2.98596636682e-06, weak: 4.26566623831e-07, empty: 6.8250659813e-06, closed_empty: 4.26566623831e-07, off_command: 0.0067797729354}
              4: {idle: 0.99766814424, holding: 0.000562861735157, weak: 8.04088193081e-05, empty: 0.00128654110893, closed_empty: 8.04088193081e-05, off_command: 0.000321635277232}
              8: {idle: 0.998800008028, holding: 2.53367489198e-08, weak: 3.61953555998e-09, empty: 5.79125689596e-08, closed_empty: 3.61953555998e-09, off_command: 0.00119990148402}
              16: {idle: 0.995986143425, holding: 1.80616227949e-08, weak: 2.58023182784e-09, empty: 0.00401382303168, closed_empty: 2.58023182784e-09, off_command: 1.03209273114e-08}
              32: {idle: 0.837722124282, holding: 0.0748892207214, weak: 1.29379430087e-06, empty: 0.0873808922304, closed_empty: 1.29379430087e-06, off_command: 5.17517720347e-06}
            holding:
              1: {idle: 0.0141865301937, holding: 0.910572102439, weak: 0.0452055012886, empty: 0.028846567609, closed_empty: 0.000594649234729, off_command: 0.000594649234729}
              2: {idle: 0.0201159256122, holding: 0.914741822531, weak: 0.0307508421353, empty: 0.033582394702, closed_empty: 0.000404507509524, off_command: 0.000404507509524}
              4: {idle: 0.00941238136844, holding: 0.85004940023, weak: 0.029832470026, empty: 0.109268393087, closed_empty: 0.000718677644062, off_command: 0.000718677644062}
              8: {idle: 0.00360136653754, holding: 0.875031827052, weak: 0.0190419679549, empty: 0.101407379281, closed_empty: 0.000458729587466, off_command: 0.000458729587466}
              16: {idle: 0.00381343874987, holding: 0.982892126951, weak: 0.004046132178, empty: 0.00809226435599, closed_empty: 0.000578018882571, off_command: 0.000578018882571}
              32: {idle: 0.0176351715234, holding: 0.955016937263, weak: 0.00832327123888, empty: 0.0166465424778, closed_empty: 0.00118903874841, off_command: 0.00118903874841}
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
          success: {idle: 0.585880648592, holding: 0.413790067106, weak: 6.34012910559e-08, empty: 0.000325924033923, closed_empty: 3.23346584385e-06, off_command: 6.34012910559e-08}
          failure: {idle: 0.585880648592, holding: 0.10137560622, weak: 0.0228095113995, empty: 0.227588235964, closed_empty: 0.0420708765813, off_command: 0.020275121244}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.986388552579, holding: 0.011962135634, weak: 1.77891424461e-07, empty: 1.77891424461e-07, closed_empty: 0.00164877811289, off_command: 1.77891424461e-07}
              2: {idle: 0.999602680932, holding: 0.000205872004168, weak: 8.19598863489e-08, empty: 8.19598863489e-08, closed_empty: 0.000191201184512, off_command: 8.19598863489e-08}
              4: {idle: 0.999926383117, holding: 3.03717180383e-06, weak: 1.51858590192e-08, empty: 1.51858590192e-08, closed_empty: 7.05341535383e-05, off_command: 1.51858590192e-08}
              8: {idle: 0.999980446985, holding: 1.74580491444e-05, weak: 8.72902457218e-08, empty: 8.72902457218e-08, closed_empty: 1.83309516016e-06, off_command: 8.72902457218e-08}
              16: {idle: 0.999967323842, holding: 3.26096041347e-05, weak: 2.77308707568e-09, empty: 2.77308707568e-09, closed_empty: 5.82348285892e-08, off_command: 2.77308707568e-09}
              32: {idle: 0.997511033104, holding: 0.0023061155318, weak: 6.07919524442e-09, empty: 6.07919524442e-09, closed_empty: 0.00018283312655, off_command: 6.07919524442e-09}
            holding:
              1: {idle: 0.00130795086717, holding: 0.998691251768, weak: 9.9670606458e-08, empty: 4.9835303229e-07, closed_empty: 9.9670606458e-08, off_command: 9.9670606458e-08}
              2: {idle: 0.000988129830619, holding: 0.99901165233, weak: 2.72299416807e-08, empty: 1.36149708403e-07, closed_empty: 2.72299416807e-08, off_command: 2.72299416807e-08}
              4: {idle: 0.00024447865177, holding: 0.999737350448, weak: 7.36263201022e-09, empty: 1.81488126293e-05, closed_empty: 7.36263201022e-09, off_command: 7.36263201022e-09}
              8: {idle: 0.0026303802371, holding: 0.994773863154, weak: 2.05896379316e-09, empty: 0.00259575043246, closed_empty: 2.05896379316e-09, off_command: 2.05896379316e-09}
              16: {idle: 0.0787205655541, holding: 0.921279427624, weak: 8.52685444517e-10, empty: 4.26342722258e-09, closed_empty: 8.52685444517e-10, off_command: 8.52685444517e-10}
              32: {idle: 0.0176351715234, holding: 0.981835096042, weak: 1.07494852393e-07, empty: 0.000529409949969, closed_empty: 1.07494852393e-07, off_command: 1.07494852393e-07}
            weak:
              1: {idle: 0.0188679245283, holding: 0.971706803527, weak: 6.4556657157e-05, empty: 0.0060037691156, closed_empty: 0.00329238951501, off_command: 6.4556657157e-05}
              2: {idle: 0.0181132075472, holding: 0.972454270299, weak: 6.4606316124e-05, empty: 0.00600838739953, closed_empty: 0.00329492212232, off_command: 6.4606316124e-05}
              4: {idle: 0.019688269073, holding: 0.970894339644, weak: 6.45026800189e-05, empty: 0.00599874924176, closed_empty: 0.00328963668096, off_command: 6.45026800189e-05}
              8: {idle: 0.0266370699223, holding: 0.964012292639, weak: 6.4045461908e-05, empty: 0.00595622795744, closed_empty: 0.00326631855731, off_command: 6.4045461908e-05}
              16: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
              32: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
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
              1: {idle: 0.211764705882, holding: 0.780663090345, weak: 5.18644094037e-05, empty: 0.00482339007455, closed_empty: 0.00264508487959, off_command: 5.18644094037e-05}
              2: {idle: 0.0840336134454, holding: 0.907167130571, weak: 6.02688765992e-05, empty: 0.00560500552373, closed_empty: 0.00307371270656, off_command: 6.02688765992e-05}
              4: {idle: 0.0735294117647, holding: 0.917570423353, weak: 6.09600334409e-05, empty: 0.00566928311001, closed_empty: 0.00310896170549, off_command: 6.09600334409e-05}
              8: {idle: 0.0588235294118, holding: 0.932135033247, weak: 6.19276530194e-05, empty: 0.0057592717308, closed_empty: 0.00315831030399, off_command: 6.19276530194e-05}
              16: {idle: 0.0420168067227, holding: 0.948780301698, weak: 6.30335039661e-05, empty: 0.00586211586885, closed_empty: 0.00321470870227, off_command: 6.30335039661e-05}
              32: {idle: 0.12091503268, holding: 0.870640013693, weak: 5.78421481327e-05, empty: 0.00537931977634, closed_empty: 0.00294994955477, off_command: 5.78421481327e-05}
          failure:
            idle:
              1: {idle: 0.986388552579, holding: 0.00328552179131, weak: 0.000469360255901, empty: 0.00750976409442, closed_empty: 0.000469360255901, off_command: 0.0018774410236}
              2: {idle: 0.999602680932, holding: 8.47152673276e-06, weak: 1.21021810468e-06, empty: 1.93634896749e-05, closed_empty: 1.21021810468e-06, off_command: 0.000367063615722}
              4: {idle: 0.999926383117, holding: 1.77695924288e-05, weak: 2.53851320412e-06, empty: 4.06162112659e-05, closed_empty: 2.53851320412e-06, off_command: 1.01540528165e-05}
              8: {idle: 0.999980446985, holding: 2.18083964694e-07, weak: 3.11548520992e-08, empty: 4.98477633587e-07, closed_empty: 3.11548520992e-08, off_command: 1.87741437395e-05}
              16: {idle: 0.999967323842, holding: 9.438405631e-08, weak: 1.34834366157e-08, empty: 3.25008735487e-05, closed_empty: 1.34834366157e-08, off_command: 5.39337464629e-08}
              32: {idle: 0.997511033104, holding: 0.00114470004704, weak: 6.34948964298e-07, empty: 0.0013404571551, closed_empty: 6.34948964298e-07, off_command: 2.53979585719e-06}
            holding:
              1: {idle: 0.00130795086717, holding: 0.845741651623, weak: 0.0918935903701, empty: 0.0586392052267, closed_empty: 0.00120880095635, off_command: 0.00120880095635}
              2: {idle: 0.000988129830619, holding: 0.865588222624, weak: 0.0629835384233, empty: 0.0687830934109, closed_empty: 0.000828507855379, off_command: 0.000828507855379}
              4: {idle: 0.00024447865177, holding: 0.857916619706, weak: 0.030108569967, empty: 0.110279673643, closed_empty: 0.000725329016037, off_command: 0.000725329016037}
              8: {idle: 0.0026303802371, holding: 0.875884541907, weak: 0.019060524273, empty: 0.101506200347, closed_empty: 0.00045917661753, off_command: 0.00045917661753}
              16: {idle: 0.0787205655541, holding: 0.908984660165, weak: 0.00374188782467, empty: 0.00748377564933, closed_empty: 0.000534555403524, off_command: 0.000534555403524}
              32: {idle: 0.0176351715234, holding: 0.955016937263, weak: 0.00832327123888, empty: 0.0166465424778, closed_empty: 0.00118903874841, off_command: 0.00118903874841}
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
          success: {idle: 0.365777328672, holding: 0.633931411338, weak: 2.84397314807e-08, empty: 0.00028975268406, closed_empty: 1.45042630552e-06, off_command: 2.84397314807e-08}
          failure: {idle: 0.365777328672, holding: 0.258116131042, weak: 0.105615546449, empty: 0.255368653971, closed_empty: 0.0102045057635, off_command: 0.00491783410288}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            idle:
              1: {idle: 0.990085488915, holding: 0.00871316052351, weak: 1.29575235101e-07, empty: 1.29575235101e-07, closed_empty: 0.00120096183531, off_command: 1.29575235101e-07}
              2: {idle: 0.999719227858, holding: 0.000145482882946, weak: 5.79183196865e-08, empty: 5.79183196865e-08, closed_empty: 0.000135115503722, off_command: 5.79183196865e-08}
              4: {idle: 0.999948877165, holding: 2.109147086e-06, weak: 1.054573543e-08, empty: 1.054573543e-08, closed_empty: 4.89820510684e-05, off_command: 1.054573543e-08}
              8: {idle: 0.999986548635, holding: 1.20101472839e-05, weak: 6.00507364194e-08, empty: 6.00507364194e-08, closed_empty: 1.26106546481e-06, off_command: 6.00507364194e-08}
              16: {idle: 0.9999776303, holding: 2.23241375979e-05, weak: 1.89842161814e-09, empty: 1.89842161814e-09, closed_empty: 3.9866853981e-08, off_command: 1.89842161814e-09}
              32: {idle: 0.997650471025, holding: 0.00217692138436, weak: 5.73862408227e-09, empty: 5.73862408227e-09, closed_empty: 0.000172590374362, off_command: 5.73862408227e-09}
            holding:
              1: {idle: 0.000826074231897, holding: 0.99917343075, weak: 6.18772973242e-08, empty: 3.09386486621e-07, closed_empty: 6.18772973242e-08, off_command: 6.18772973242e-08}
              2: {idle: 0.000609817266897, holding: 0.999390050451, weak: 1.65353251912e-08, empty: 8.26766259559e-08, closed_empty: 1.65353251912e-08, off_command: 1.65353251912e-08}
              4: {idle: 0.000149770705589, holding: 0.999839226235, weak: 4.45830824202e-09, empty: 1.09896842346e-05, closed_empty: 4.45830824202e-09, off_command: 4.45830824202e-09}
              8: {idle: 0.00322910819228, holding: 0.996767728096, weak: 1.28189826654e-09, empty: 3.15986612082e-06, closed_empty: 1.28189826654e-09, off_command: 1.28189826654e-09}
              16: {idle: 0.000114456427702, holding: 0.999885540074, weak: 4.37303181963e-10, empty: 2.18651590982e-09, closed_empty: 4.37303181963e-10, off_command: 4.37303181963e-10}
              32: {idle: 0.0318086237853, holding: 0.967240611191, weak: 3.06120551655e-10, empty: 0.000950764105219, closed_empty: 3.06120551655e-10, off_command: 3.06120551655e-10}
            weak:
              1: {idle: 0.0174165457184, holding: 0.973144239627, weak: 6.46521551705e-05, empty: 0.00601265043086, closed_empty: 0.0032972599137, off_command: 6.46521551705e-05}
              2: {idle: 0.0167198838897, holding: 0.973834208955, weak: 6.4697994217e-05, empty: 0.00601691346218, closed_empty: 0.00329959770507, off_command: 6.4697994217e-05}
              4: {idle: 0.019688269073, holding: 0.970894339644, weak: 6.45026800189e-05, empty: 0.00599874924176, closed_empty: 0.00328963668096, off_command: 6.45026800189e-05}
              8: {idle: 0.0266370699223, holding: 0.964012292639, weak: 6.4045461908e-05, empty: 0.00595622795744, closed_empty: 0.00326631855731, off_command: 6.4045461908e-05}
              16: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
              32: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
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
              1: {idle: 0.211764705882, holding: 0.780663090345, weak: 5.18644094037e-05, empty: 0.00482339007455, closed_empty: 0.00264508487959, off_command: 5.18644094037e-05}
              2: {idle: 0.0840336134454, holding: 0.907167130571, weak: 6.02688765992e-05, empty: 0.00560500552373, closed_empty: 0.00307371270656, off_command: 6.02688765992e-05}
              4: {idle: 0.0735294117647, holding: 0.917570423353, weak: 6.09600334409e-05, empty: 0.00566928311001, closed_empty: 0.00310896170549, off_command: 6.09600334409e-05}
              8: {idle: 0.0588235294118, holding: 0.932135033247, weak: 6.19276530194e-05, empty: 0.0057592717308, closed_empty: 0.00315831030399, off_command: 6.19276530194e-05}
              16: {idle: 0.0420168067227, holding: 0.948780301698, weak: 6.30335039661e-05, empty: 0.00586211586885, closed_empty: 0.00321470870227, off_command: 6.30335039661e-05}
              32: {idle: 0.12091503268, holding: 0.870640013693, weak: 5.78421481327e-05, empty: 0.00537931977634, closed_empty: 0.00294994955477, off_command: 5.78421481327e-05}
          failure:
            idle:
              1: {idle: 0.990085488915, holding: 0.00239315784799, weak: 0.00034187969257, empty: 0.00547007508112, closed_empty: 0.00034187969257, off_command: 0.00136751877028}
              2: {idle: 0.999719227858, holding: 5.98654555781e-06, weak: 8.55220793973e-07, empty: 1.36835327036e-05, closed_empty: 8.55220793973e-07, off_command: 0.000259391621777}
              4: {idle: 0.999948877165, holding: 1.23399947423e-05, weak: 1.76285639175e-06, empty: 2.8205702268e-05, closed_empty: 1.76285639175e-06, off_command: 7.05142556701e-06}
              8: {idle: 0.999986548635, holding: 1.50029394153e-07, weak: 2.14327705933e-08, empty: 3.42924329493e-07, closed_empty: 2.14327705933e-08, off_command: 1.29155456933e-05}
              16: {idle: 0.9999776303, holding: 6.461417475e-08, weak: 9.23059639286e-09, empty: 2.22497019635e-05, closed_empty: 9.23059639286e-09, off_command: 3.69223855714e-08}
              32: {idle: 0.997650471025, holding: 0.00108057119287, weak: 5.99377593749e-07, empty: 0.00126536151616, closed_empty: 5.99377593749e-07, off_command: 2.397510375e-06}
            holding:
              1: {idle: 0.000826074231897, holding: 0.759081985867, weak: 0.0688401569838, empty: 0.169440687121, closed_empty: 0.000905547897981, off_command: 0.000905547897981}
              2: {idle: 0.000609817266897, holding: 0.885130212878, weak: 0.0539371942984, empty: 0.0589037574996, closed_empty: 0.00070950902874, off_command: 0.00070950902874}
              4: {idle: 0.000149770705589, holding: 0.857997891096, weak: 0.0301114221851, empty: 0.110290120559, closed_empty: 0.000725397727257, off_command: 0.000725397727257}
              8: {idle: 0.00322910819228, holding: 0.694011397054, weak: 0.123632458817, empty: 0.178515697631, closed_empty: 0.000305669152802, off_command: 0.000305669152802}
              16: {idle: 0.000114456427702, holding: 0.989905074656, weak: 0.00303753401794, empty: 0.00607506803587, closed_empty: 0.000433933431134, off_command: 0.000433933431134}
              32: {idle: 0.0318086237853, holding: 0.941238057383, weak: 0.00820318399212, empty: 0.0164063679842, closed_empty: 0.00117188342745, off_command: 0.00117188342745}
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
          1: {idle: 0.933077050179, holding: 0.0588138335337, weak: 8.74632836933e-07, empty: 8.74632836933e-07, closed_empty: 0.00810649238837, off_command: 8.74632836933e-07}
          2: {idle: 0.99649034823, holding: 0.00181853603682, weak: 7.23978996082e-07, empty: 7.23978996082e-07, closed_empty: 0.00168894379652, off_command: 7.23978996082e-07}
          4: {idle: 0.998773051951, holding: 5.0619530064e-05, weak: 2.5309765032e-07, empty: 2.5309765032e-07, closed_empty: 0.00117556922564, off_command: 2.5309765032e-07}
          8: {idle: 0.999367785847, holding: 0.000564476922342, weak: 2.82238461171e-06, empty: 2.82238461171e-06, closed_empty: 5.92700768459e-05, off_command: 2.82238461171e-06}
          16: {idle: 0.997919617926, holding: 0.00207614479658, weak: 1.76553210485e-07, empty: 1.76553210485e-07, closed_empty: 3.70761742019e-06, off_command: 1.76553210485e-07}
          32: {idle: 0.930101513006, holding: 0.0647634111846, weak: 1.70724066448e-07, empty: 1.70724066448e-07, closed_empty: 0.00513456363727, off_command: 1.70724066448e-07}
        holding:
          1: {idle: 0.00653975433585, holding: 0.993453065203, weak: 8.9755759808e-07, empty: 4.4877879904e-06, closed_empty: 8.9755759808e-07, off_command: 8.9755759808e-07}
          2: {idle: 0.00889316847558, holding: 0.991103126529, weak: 4.63124475222e-07, empty: 2.31562237611e-06, closed_empty: 4.63124475222e-07, off_command: 4.63124475222e-07}
          4: {idle: 0.00415613708009, holding: 0.995244152107, weak: 2.42995663482e-07, empty: 0.000598981826082, closed_empty: 2.42995663482e-07, off_command: 2.42995663482e-07}
          8: {idle: 0.00259242107861, holding: 0.997080669179, weak: 1.32459925664e-07, empty: 0.000326512362485, closed_empty: 1.32459925664e-07, off_command: 1.32459925664e-07}
          16: {idle: 0.0108542845604, holding: 0.989145056532, weak: 8.23634463491e-08, empty: 4.11817231746e-07, closed_empty: 8.23634463491e-08, off_command: 8.23634463491e-08}
          32: {idle: 0.0176351715234, holding: 0.981835096042, weak: 1.07494852393e-07, empty: 0.000529409949969, closed_empty: 1.07494852393e-07, off_command: 1.07494852393e-07}
        weak:
          1: {idle: 0.0188679245283, holding: 0.971706803527, weak: 6.4556657157e-05, empty: 0.0060037691156, closed_empty: 0.00329238951501, off_command: 6.4556657157e-05}
          2: {idle: 0.0181132075472, holding: 0.972454270299, weak: 6.4606316124e-05, empty: 0.00600838739953, closed_empty: 0.00329492212232, off_command: 6.4606316124e-05}
          4: {idle: 0.019688269073, holding: 0.970894339644, weak: 6.45026800189e-05, empty: 0.00599874924176, closed_empty: 0.00328963668096, off_command: 6.45026800189e-05}
          8: {idle: 0.0266370699223, holding: 0.964012292639, weak: 6.4045461908e-05, empty: 0.00595622795744, closed_empty: 0.00326631855731, off_command: 6.4045461908e-05}
          16: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
          32: {idle: 0.0377358490566, holding: 0.953020134228, weak: 6.33151829809e-05, empty: 0.00588831201722, closed_empty: 0.00322907433202, off_command: 6.33151829809e-05}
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
          1: {idle: 0.211764705882, holding: 0.780663090345, weak: 5.18644094037e-05, empty: 0.00482339007455, closed_empty: 0.00264508487959, off_command: 5.18644094037e-05}
          2: {idle: 0.0840336134454, holding: 0.907167130571, weak: 6.02688765992e-05, empty: 0.00560500552373, closed_empty: 0.00307371270656, off_command: 6.02688765992e-05}
          4: {idle: 0.0735294117647, holding: 0.917570423353, weak: 6.09600334409e-05, empty: 0.00566928311001, closed_empty: 0.00310896170549, off_command: 6.09600334409e-05}
          8: {idle: 0.0588235294118, holding: 0.932135033247, weak: 6.19276530194e-05, empty: 0.0057592717308, closed_empty: 0.00315831030399, off_command: 6.19276530194e-05}
          16: {idle: 0.0420168067227, holding: 0.948780301698, weak: 6.30335039661e-05, empty: 0.00586211586885, closed_empty: 0.00321470870227, off_command: 6.30335039661e-05}
          32: {idle: 0.12091503268, holding: 0.870640013693, weak: 5.78421481327e-05, empty: 0.00537931977634, closed_empty: 0.00294994955477, off_command: 5.78421481327e-05}
      failure:
        idle:
          1: {idle: 0.933077050179, holding: 0.0161538154739, weak: 0.00230768792485, empty: 0.0369230067975, closed_empty: 0.00230768792485, off_command: 0.00923075169939}
          2: {idle: 0.99649034823, holding: 7.48318194727e-05, weak: 1.06902599247e-05, empty: 0.000171044158795, closed_empty: 1.06902599247e-05, off_command: 0.00324239527221}
          4: {idle: 0.998773051951, holding: 0.000296159873814, weak: 4.23085534019e-05, empty: 0.000676936854431, closed_empty: 4.23085534019e-05, off_command: 0.000169234213608}
          8: {idle: 0.999367785847, holding: 7.05138152513e-06, weak: 1.00734021788e-06, empty: 1.6117443486e-05, closed_empty: 1.00734021788e-06, off_command: 0.000607030647578}
          16: {idle: 0.997919617926, holding: 6.00911825173e-06, weak: 8.58445464533e-07, empty: 0.0020692222826, closed_empty: 8.58445464533e-07, off_command: 3.43378185813e-06}
          32: {idle: 0.930101513006, holding: 0.0321469929878, weak: 1.7831483414e-05, empty: 0.0376445051058, closed_empty: 1.7831483414e-05, off_command: 7.13259336562e-05}
        holding:
          1: {idle: 0.00653975433585, holding: 0.841311102576, weak: 0.0914121915192, empty: 0.0583320146392, closed_empty: 0.00120246846473, off_command: 0.00120246846473}
          2: {idle: 0.00889316847558, holding: 0.8587389463, weak: 0.0624851586541, empty: 0.0682388225892, closed_empty: 0.000821951990719, off_command: 0.000821951990719}
          4: {idle: 0.00415613708009, holding: 0.854559922289, weak: 0.0299907667251, empty: 0.10984819174, closed_empty: 0.000722491082864, off_command: 0.000722491082864}
          8: {idle: 0.00259242107861, holding: 0.875917877433, weak: 0.0190612497027, empty: 0.101510063599, closed_empty: 0.000459194093457, off_command: 0.000459194093457}
          16: {idle: 0.0108542845604, holding: 0.975945243522, weak: 0.00401753493135, empty: 0.00803506986271, closed_empty: 0.000573933561622, off_command: 0.000573933561622}
          32: {idle: 0.0176351715234, holding: 0.955016937263, weak: 0.00832327123888, empty: 0.0166465424778, closed_empty: 0.00118903874841, off_command: 0.00118903874841}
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
      success: {no_reference: 0.00958540544719, consistent: 0.979249443288, common_shift: 0.000109462267302, partial_shift: 0.0110556889976}
      failure: {no_reference: 0.00958540544719, consistent: 0.00264698778054, common_shift: 0.973209173979, partial_shift: 0.014558432793}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0338983050847, pose: 0.00847457627119, held: 0.364406779661, grip: 0.127118644068, still: 0.169491525424, seen: 0.296610169492}
      failure: {effect: 0.015625, pose: 0.90625, held: 0.015625, grip: 0.015625, still: 0.03125, seen: 0.015625}
    by_action:  # the emissions within these actions
      move-to-loc:
        onset: 0.267928367928
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.000637801978986, consistent: 0.999348078229, common_shift: 1.38429331165e-07, partial_shift: 1.39813624477e-05}
          failure: {no_reference: 0.000637801978986, consistent: 0.0323646097182, common_shift: 0.837368414555, partial_shift: 0.129629173748}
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
              1: {no_reference: 3.61133258737e-07, consistent: 0.999406716872, common_shift: 1.23008812495e-08, partial_shift: 0.000592909693755}
              2: {no_reference: 2.80937784568e-05, consistent: 0.999896412731, common_shift: 3.44367573742e-09, partial_shift: 7.54900473438e-05}
              4: {no_reference: 3.22034938778e-08, consistent: 0.999972100701, common_shift: 1.05949557092e-09, partial_shift: 2.78660357791e-05}
              8: {no_reference: 0.00221568121301, consistent: 0.997759080453, common_shift: 1.68235081174e-06, partial_shift: 2.355598354e-05}
              16: {no_reference: 0.0013124795183, consistent: 0.998684238672, common_shift: 1.24773051658e-10, partial_shift: 3.28168462162e-06}
              32: {no_reference: 4.06342458516e-07, consistent: 0.999999389496, common_shift: 4.63699767669e-11, partial_shift: 2.04114680235e-07}
            common_shift:
              1: {no_reference: 1.36718424559e-05, consistent: 0.266612237559, common_shift: 0.60006797182, partial_shift: 0.133306118779}
              2: {no_reference: 1.02862139018e-05, consistent: 0.388920150506, common_shift: 0.499994856893, partial_shift: 0.111074706387}
              4: {no_reference: 3.08169971148e-05, consistent: 0.333323061001, common_shift: 0.499984591501, partial_shift: 0.1666615305}
              8: {no_reference: 1.67292270052e-05, consistent: 0.333327756924, common_shift: 0.499991635386, partial_shift: 0.166663878462}
              16: {no_reference: 1.16924704875e-05, consistent: 0.333329435843, common_shift: 0.499994153765, partial_shift: 0.166664717922}
              32: {no_reference: 1.6092596802e-05, consistent: 0.333327969134, common_shift: 0.499991953702, partial_shift: 0.166663984567}
            partial_shift:
              1: {no_reference: 0.00037529393138, consistent: 0.339139690855, common_shift: 0.000181868892858, partial_shift: 0.660303146321}
              2: {no_reference: 0.000307333259701, consistent: 0.115127171284, common_shift: 0.000188497418117, partial_shift: 0.884376998039}
              4: {no_reference: 0.000370290012295, consistent: 0.0504768528953, common_shift: 0.000157062198971, partial_shift: 0.948995794893}
              8: {no_reference: 0.000415066929542, consistent: 0.0378532054733, common_shift: 0.000117782851916, partial_shift: 0.961613944745}
              16: {no_reference: 0.000381861575179, consistent: 0.00345501594492, common_shift: 0.000107969248279, partial_shift: 0.996055153232}
              32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
          failure:
            no_reference:
              1: {no_reference: 0.601801801802, consistent: 0.00106422681033, common_shift: 0.391280723931, partial_shift: 0.00585324745681}
              2: {no_reference: 0.876876876877, consistent: 0.000329059571821, common_shift: 0.120984235906, partial_shift: 0.00180982764502}
              4: {no_reference: 0.923723723724, consistent: 0.000203856417665, common_shift: 0.0749512095615, partial_shift: 0.00112121029716}
              8: {no_reference: 0.993993993994, consistent: 1.60516864303e-05, common_shift: 0.00590167004421, partial_shift: 8.82842753667e-05}
              16: {no_reference: 0.996512641674, consistent: 9.32033405631e-06, common_shift: 0.0034267761547, partial_shift: 5.12618373097e-05}
              32: {no_reference: 0.99580162687, consistent: 1.12205963396e-05, common_shift: 0.0041254392542, partial_shift: 6.1713279868e-05}
            consistent:
              1: {no_reference: 3.61133258737e-07, consistent: 0.290678775339, common_shift: 0.688509113788, partial_shift: 0.0208117497399}
              2: {no_reference: 2.80937784568e-05, consistent: 0.116329894457, common_shift: 0.858239670793, partial_shift: 0.0254023409715}
              4: {no_reference: 3.22034938778e-08, consistent: 0.0158071992543, common_shift: 0.86124115045, partial_shift: 0.122951618092}
              8: {no_reference: 0.00221568121301, consistent: 0.00558733070588, common_shift: 0.986609657375, partial_shift: 0.00558733070588}
              16: {no_reference: 0.0013124795183, consistent: 0.0818596328264, common_shift: 0.834968254829, partial_shift: 0.0818596328264}
              32: {no_reference: 4.06342458516e-07, consistent: 0.081967179808, common_shift: 0.836065234042, partial_shift: 0.081967179808}
            common_shift:
              1: {no_reference: 1.36718424559e-05, consistent: 2.01940486535e-06, common_shift: 0.926948851417, partial_shift: 0.0730354573354}
              2: {no_reference: 1.02862139018e-05, consistent: 1.52302936256e-06, common_shift: 0.999972960463, partial_shift: 1.52302936256e-05}
              4: {no_reference: 3.08169971148e-05, consistent: 7.85338776701e-06, common_shift: 0.987537303825, partial_shift: 0.01242402579}
              8: {no_reference: 1.67292270052e-05, consistent: 4.2314552723e-06, common_shift: 0.999936724765, partial_shift: 4.2314552723e-05}
              16: {no_reference: 1.16924704875e-05, consistent: 2.9495997857e-06, common_shift: 0.999955861932, partial_shift: 2.9495997857e-05}
              32: {no_reference: 1.6092596802e-05, consistent: 4.06905527649e-06, common_shift: 0.999939147795, partial_shift: 4.06905527649e-05}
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
          success: {no_reference: 0.000207109129708, consistent: 0.998679407372, common_shift: 4.4142389751e-08, partial_shift: 0.00111343935542}
          failure: {no_reference: 0.000207109129708, consistent: 0.018619309579, common_shift: 0.92507052483, partial_shift: 0.0561030564614}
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
              1: {no_reference: 1.23710009048e-07, consistent: 0.999807124243, common_shift: 3.99887348139e-09, partial_shift: 0.000192748048138}
              2: {no_reference: 0.0017915953189, consistent: 0.99818502671, common_shift: 1.06639857652e-09, partial_shift: 2.3376904554e-05}
              4: {no_reference: 9.43146641508e-09, consistent: 0.999991997256, common_shift: 3.03902465672e-10, partial_shift: 7.99300838458e-06}
              8: {no_reference: 3.17047172245e-06, consistent: 0.997837990387, common_shift: 3.99285232526e-07, partial_shift: 0.00215843985575}
              16: {no_reference: 1.91607999356e-06, consistent: 0.999997363963, common_shift: 2.73724865384e-11, partial_shift: 7.19930040462e-07}
              32: {no_reference: 0.000405242645829, consistent: 0.999594646784, common_shift: 2.51131705528e-11, partial_shift: 1.105449503e-07}
            common_shift:
              1: {no_reference: 1.16210660876e-05, consistent: 0.266612784328, common_shift: 0.600069202442, partial_shift: 0.133306392164}
              2: {no_reference: 8.43997038098e-06, consistent: 0.388920868555, common_shift: 0.499995780015, partial_shift: 0.11107491146}
              4: {no_reference: 3.08169971148e-05, consistent: 0.333323061001, common_shift: 0.499984591501, partial_shift: 0.1666615305}
              8: {no_reference: 1.67292270052e-05, consistent: 0.333327756924, common_shift: 0.499991635386, partial_shift: 0.166663878462}
              16: {no_reference: 1.16924704875e-05, consistent: 0.333329435843, common_shift: 0.499994153765, partial_shift: 0.166664717922}
              32: {no_reference: 1.6092596802e-05, consistent: 0.333327969134, common_shift: 0.499991953702, partial_shift: 0.166663984567}
            partial_shift:
              1: {no_reference: 0.000258014577824, consistent: 0.150703209165, common_shift: 8.08169215813e-05, partial_shift: 0.848957959336}
              2: {no_reference: 0.000358555469652, consistent: 0.243400417546, common_shift: 0.000125635970743, partial_shift: 0.756115391014}
              4: {no_reference: 0.000509148766905, consistent: 0.050469841146, common_shift: 0.000157040381431, partial_shift: 0.948863969706}
              8: {no_reference: 0.000415066929542, consistent: 0.0378532054733, common_shift: 0.000117782851916, partial_shift: 0.961613944745}
              16: {no_reference: 0.000381861575179, consistent: 0.00345501594492, common_shift: 0.000107969248279, partial_shift: 0.996055153232}
              32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
          failure:
            no_reference:
              1: {no_reference: 0.601801801802, consistent: 0.00106422681033, common_shift: 0.391280723931, partial_shift: 0.00585324745681}
              2: {no_reference: 0.876876876877, consistent: 0.000329059571821, common_shift: 0.120984235906, partial_shift: 0.00180982764502}
              4: {no_reference: 0.923723723724, consistent: 0.000203856417665, common_shift: 0.0749512095615, partial_shift: 0.00112121029716}
              8: {no_reference: 0.993993993994, consistent: 1.60516864303e-05, common_shift: 0.00590167004421, partial_shift: 8.82842753667e-05}
              16: {no_reference: 0.996512641674, consistent: 9.32033405631e-06, common_shift: 0.0034267761547, partial_shift: 5.12618373097e-05}
              32: {no_reference: 0.99580162687, consistent: 1.12205963396e-05, common_shift: 0.0041254392542, partial_shift: 6.1713279868e-05}
            consistent:
              1: {no_reference: 1.23710009048e-07, consistent: 0.339125462751, common_shift: 0.636594022743, partial_shift: 0.0242803907955}
              2: {no_reference: 0.0017915953189, consistent: 0.02324396628, common_shift: 0.868518810136, partial_shift: 0.106445628265}
              4: {no_reference: 9.43146641508e-09, consistent: 0.0594843299868, common_shift: 0.816744688317, partial_shift: 0.123770972264}
              8: {no_reference: 3.17047172245e-06, consistent: 0.00808930340883, common_shift: 0.983818222711, partial_shift: 0.00808930340883}
              16: {no_reference: 1.91607999356e-06, consistent: 0.081967056059, common_shift: 0.836063971802, partial_shift: 0.081967056059}
              32: {no_reference: 0.000405242645829, consistent: 0.0819339965044, common_shift: 0.835726764345, partial_shift: 0.0819339965044}
            common_shift:
              1: {no_reference: 1.16210660876e-05, consistent: 1.68283866602e-06, common_shift: 0.994679037367, partial_shift: 0.00530765872829}
              2: {no_reference: 8.43997038098e-06, consistent: 1.21842430723e-06, common_shift: 0.999978157362, partial_shift: 1.21842430723e-05}
              4: {no_reference: 3.08169971148e-05, consistent: 7.85338776701e-06, common_shift: 0.987537303825, partial_shift: 0.01242402579}
              8: {no_reference: 1.67292270052e-05, consistent: 4.2314552723e-06, common_shift: 0.999936724765, partial_shift: 4.2314552723e-05}
              16: {no_reference: 1.16924704875e-05, consistent: 2.9495997857e-06, common_shift: 0.999955861932, partial_shift: 2.9495997857e-05}
              32: {no_reference: 1.6092596802e-05, consistent: 4.06905527649e-06, common_shift: 0.999939147795, partial_shift: 4.06905527649e-05}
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
          success: {no_reference: 0.00725209983516, consistent: 0.907037905281, common_shift: 0.000803536332108, partial_shift: 0.0849064585519}
          failure: {no_reference: 0.00725209983516, consistent: 5.12000124342e-06, common_shift: 0.98594465904, partial_shift: 0.00679812112403}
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
              1: {no_reference: 2.51776004331e-07, consistent: 0.94163345947, common_shift: 8.20058786532e-09, partial_shift: 0.0583662805532}
              2: {no_reference: 1.97858906641e-05, consistent: 0.980166833659, common_shift: 2.31394018471e-09, partial_shift: 0.0198133781365}
              4: {no_reference: 2.01437492569e-08, consistent: 0.993759031388, common_shift: 6.41852092105e-10, partial_shift: 0.00624094782682}
              8: {no_reference: 0.00240806635139, consistent: 0.990340814285, common_shift: 0.00120717725889, partial_shift: 0.00604394210488}
              16: {no_reference: 6.8569275823e-06, consistent: 0.996894594298, common_shift: 9.82469290336e-11, partial_shift: 0.00309854867653}
              32: {no_reference: 8.59545895661e-07, consistent: 0.999998707139, common_shift: 9.84163832875e-11, partial_shift: 4.33216274953e-07}
            common_shift:
              1: {no_reference: 6.36770744523e-06, consistent: 0.213288869178, common_shift: 0.680060328526, partial_shift: 0.106644434589}
              2: {no_reference: 2.53199111429e-06, consistent: 0.425949371167, common_shift: 0.499998734004, partial_shift: 0.0740493628373}
              4: {no_reference: 9.98121364041e-07, consistent: 0.333333000626, common_shift: 0.499999500939, partial_shift: 0.166666500313}
              8: {no_reference: 2.94140255036e-07, consistent: 0.333333235287, common_shift: 0.49999985293, partial_shift: 0.166666617643}
              16: {no_reference: 1.43686273272e-07, consistent: 0.333333285438, common_shift: 0.499999928157, partial_shift: 0.166666642719}
              32: {no_reference: 2.72179227095e-07, consistent: 0.333333242607, common_shift: 0.49999986391, partial_shift: 0.166666621303}
            partial_shift:
              1: {no_reference: 8.78347498974e-05, consistent: 0.343221969662, common_shift: 2.02041935203e-05, partial_shift: 0.656669991394}
              2: {no_reference: 8.43659928592e-05, consistent: 0.126981744488, common_shift: 1.75299986256e-05, partial_shift: 0.87291635952}
              4: {no_reference: 6.36435958632e-05, consistent: 0.0552032415882, common_shift: 1.08300621331e-05, partial_shift: 0.944722284754}
              8: {no_reference: 4.36912557413e-05, consistent: 0.0437687194514, common_shift: 6.54335676478e-06, partial_shift: 0.956181045936}
              16: {no_reference: 3.6805934957e-05, consistent: 0.000174934459776, common_shift: 5.46670186801e-06, partial_shift: 0.999782792903}
              32: {no_reference: 0.000138293010477, consistent: 0.000717358920595, common_shift: 2.24174662686e-05, partial_shift: 0.999121930603}
          failure:
            no_reference:
              1: {no_reference: 0.668168168168, consistent: 0.000886855675274, common_shift: 0.326067269943, partial_shift: 0.00487770621401}
              2: {no_reference: 0.834584584585, consistent: 0.000442090197101, common_shift: 0.162541829134, partial_shift: 0.00243149608406}
              4: {no_reference: 0.949149149149, consistent: 0.000135904278443, common_shift: 0.049967473041, partial_shift: 0.000747473531438}
              8: {no_reference: 0.996996996997, consistent: 8.02584321515e-06, common_shift: 0.0029508350221, partial_shift: 4.41421376833e-05}
              16: {no_reference: 0.998837547225, consistent: 3.10677801877e-06, common_shift: 0.00114225871823, partial_shift: 1.70872791032e-05}
              32: {no_reference: 0.997416385766, consistent: 6.90498236285e-06, common_shift: 0.00253873184874, partial_shift: 3.79774029957e-05}
            consistent:
              1: {no_reference: 2.51776004331e-07, consistent: 0.258687832447, common_shift: 0.704891279993, partial_shift: 0.0364206357841}
              2: {no_reference: 1.97858906641e-05, consistent: 0.0698852922439, common_shift: 0.860209629621, partial_shift: 0.0698852922439}
              4: {no_reference: 2.01437492569e-08, consistent: 0.0474216370225, common_shift: 0.833723484086, partial_shift: 0.118854858748}
              8: {no_reference: 0.00240806635139, consistent: 0.0181646304008, common_shift: 0.961262672847, partial_shift: 0.0181646304008}
              16: {no_reference: 6.8569275823e-06, consistent: 0.0819666510715, common_shift: 0.836059840929, partial_shift: 0.0819666510715}
              32: {no_reference: 8.59545895661e-07, consistent: 0.0819671426602, common_shift: 0.836064855134, partial_shift: 0.0819671426602}
            common_shift:
              1: {no_reference: 6.36770744523e-06, consistent: 8.90916561451e-07, common_shift: 0.938359442281, partial_shift: 0.061633299095}
              2: {no_reference: 2.53199111429e-06, consistent: 3.43910957838e-07, common_shift: 0.999993684988, partial_shift: 3.43910957838e-06}
              4: {no_reference: 9.98121364041e-07, consistent: 1.29273809254e-07, common_shift: 0.98744868904, partial_shift: 0.0125501835647}
              8: {no_reference: 2.94140255036e-07, consistent: 3.75295313126e-08, common_shift: 0.999999293035, partial_shift: 3.75295313126e-07}
              16: {no_reference: 1.43686273272e-07, consistent: 1.82355460594e-08, common_shift: 0.999999655723, partial_shift: 1.82355460594e-07}
              32: {no_reference: 2.72179227095e-07, consistent: 3.47040914922e-08, common_shift: 0.999999346076, partial_shift: 3.47040914922e-07}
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
          success: {no_reference: 0.0237446477001, consistent: 0.973430522795, common_shift: 3.43143463903e-08, partial_shift: 0.00282479519084}
          failure: {no_reference: 0.0237446477001, consistent: 0.00260914570771, common_shift: 0.9592959052, partial_shift: 0.0143503013924}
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
              1: {no_reference: 1.60323733699e-07, consistent: 0.999750758268, common_shift: 5.16749394835e-09, partial_shift: 0.000249076240332}
              2: {no_reference: 1.16360958826e-05, consistent: 0.999958724209, common_shift: 1.35203046708e-09, partial_shift: 2.96383433727e-05}
              4: {no_reference: 1.14769778885e-08, consistent: 0.997634691491, common_shift: 3.64396595663e-10, partial_shift: 0.00236529666797}
              8: {no_reference: 0.00060670643589, consistent: 0.998177375303, common_shift: 4.48532583589e-07, partial_shift: 0.00121546972829}
              16: {no_reference: 0.00215391078713, consistent: 0.997845318509, common_shift: 2.9301863442e-11, partial_shift: 7.70675024493e-07}
              32: {no_reference: 9.31824887743e-08, consistent: 0.999828480509, common_shift: 1.06090708896e-11, partial_shift: 0.000171426297615}
            common_shift:
              1: {no_reference: 5.81053304378e-05, consistent: 0.266600390885, common_shift: 0.600041308342, partial_shift: 0.133300195443}
              2: {no_reference: 4.11448556073e-05, consistent: 0.388908148835, common_shift: 0.499979427572, partial_shift: 0.111071278737}
              4: {no_reference: 3.08169971148e-05, consistent: 0.333323061001, common_shift: 0.499984591501, partial_shift: 0.1666615305}
              8: {no_reference: 1.67292270052e-05, consistent: 0.333327756924, common_shift: 0.499991635386, partial_shift: 0.166663878462}
              16: {no_reference: 1.16924704875e-05, consistent: 0.333329435843, common_shift: 0.499994153765, partial_shift: 0.166664717922}
              32: {no_reference: 1.6092596802e-05, consistent: 0.333327969134, common_shift: 0.499991953702, partial_shift: 0.166663984567}
            partial_shift:
              1: {no_reference: 0.000294873803227, consistent: 0.335607080336, common_shift: 7.27308793286e-05, partial_shift: 0.664025314981}
              2: {no_reference: 0.000330974279678, consistent: 0.0511511296658, common_shift: 8.37496115664e-05, partial_shift: 0.948434146443}
              4: {no_reference: 0.00033943251127, consistent: 0.0252327786396, common_shift: 7.85135259425e-05, partial_shift: 0.974349275323}
              8: {no_reference: 0.000207533464771, consistent: 0.0126168621695, common_shift: 3.92582342757e-05, partial_shift: 0.987136346131}
              16: {no_reference: 0.00017969956479, consistent: 0.00106301569382, common_shift: 3.32192404318e-05, partial_shift: 0.998724065501}
              32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
          failure:
            no_reference:
              1: {no_reference: 0.813626126126, consistent: 0.00049810389454, common_shift: 0.183136198559, partial_shift: 0.00273957141997}
              2: {no_reference: 0.955227955228, consistent: 0.000119658026117, common_shift: 0.0439942676023, partial_shift: 0.000658119143643}
              4: {no_reference: 0.983049716383, consistent: 4.53014261478e-05, common_shift: 0.016655824347, partial_shift: 0.000249157843813}
              8: {no_reference: 0.999249249249, consistent: 2.00646080379e-06, common_shift: 0.000737708755526, partial_shift: 1.10355344208e-05}
              16: {no_reference: 0.999741677161, consistent: 6.90395115282e-07, common_shift: 0.000253835270719, partial_shift: 3.79717313405e-06}
              32: {no_reference: 0.999657275663, consistent: 9.15967048133e-07, common_shift: 0.000336770551364, partial_shift: 5.03781876473e-06}
            consistent:
              1: {no_reference: 1.60323733699e-07, consistent: 0.258687856105, common_shift: 0.704891344457, partial_shift: 0.0364206391148}
              2: {no_reference: 1.16360958826e-05, consistent: 0.069885861806, common_shift: 0.860216640292, partial_shift: 0.069885861806}
              4: {no_reference: 1.14769778885e-08, consistent: 0.0474216374335, common_shift: 0.833723491311, partial_shift: 0.118854859778}
              8: {no_reference: 0.00060670643589, consistent: 0.0181974304225, common_shift: 0.962998432719, partial_shift: 0.0181974304225}
              16: {no_reference: 0.00215391078713, consistent: 0.0817906630502, common_shift: 0.834264763112, partial_shift: 0.0817906630502}
              32: {no_reference: 9.31824887743e-08, consistent: 0.0819672054768, common_shift: 0.836065495864, partial_shift: 0.0819672054768}
            common_shift:
              1: {no_reference: 5.81053304378e-05, consistent: 1.51456262206e-05, common_shift: 0.952157573763, partial_shift: 0.0477691752801}
              2: {no_reference: 4.11448556073e-05, consistent: 1.0661252537e-05, common_shift: 0.999841581366, partial_shift: 0.00010661252537}
              4: {no_reference: 3.08169971148e-05, consistent: 7.85338776701e-06, common_shift: 0.987537303825, partial_shift: 0.01242402579}
              8: {no_reference: 1.67292270052e-05, consistent: 4.2314552723e-06, common_shift: 0.999936724765, partial_shift: 4.2314552723e-05}
              16: {no_reference: 1.16924704875e-05, consistent: 2.9495997857e-06, common_shift: 0.999955861932, partial_shift: 2.9495997857e-05}
              32: {no_reference: 1.6092596802e-05, consistent: 4.06905527649e-06, common_shift: 0.999939147795, partial_shift: 4.06905527649e-05}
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
          success: {no_reference: 0.0030143997774, consistent: 0.991398234266, common_shift: 6.26570431241e-08, partial_shift: 0.00558730329925}
          failure: {no_reference: 0.0030143997774, consistent: 0.00266454948835, common_shift: 0.979666028548, partial_shift: 0.0146550221859}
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
              1: {no_reference: 3.76338869631e-07, consistent: 0.966433159012, common_shift: 1.24360556062e-08, partial_shift: 0.0335664522134}
              2: {no_reference: 2.90569937182e-05, consistent: 0.999895891077, common_shift: 3.42353368569e-09, partial_shift: 7.50485062248e-05}
              4: {no_reference: 2.9576622776e-08, consistent: 0.996916982114, common_shift: 9.46093905094e-10, partial_shift: 0.00308298736345}
              8: {no_reference: 9.38077766373e-06, consistent: 0.995188202287, common_shift: 1.18320522311e-06, partial_shift: 0.00480123373003}
              16: {no_reference: 5.78144760622e-06, consistent: 0.997383353018, common_shift: 8.27837609021e-11, partial_shift: 0.00261086545203}
              32: {no_reference: 1.2066811975e-07, consistent: 0.999999818831, common_shift: 1.37411604421e-11, partial_shift: 6.0486822838e-08}
            common_shift:
              1: {no_reference: 5.81053304378e-05, consistent: 0.266600390885, common_shift: 0.600041308342, partial_shift: 0.133300195443}
              2: {no_reference: 4.11448556073e-05, consistent: 0.388908148835, common_shift: 0.499979427572, partial_shift: 0.111071278737}
              4: {no_reference: 3.08169971148e-05, consistent: 0.333323061001, common_shift: 0.499984591501, partial_shift: 0.1666615305}
              8: {no_reference: 1.67292270052e-05, consistent: 0.333327756924, common_shift: 0.499991635386, partial_shift: 0.166663878462}
              16: {no_reference: 1.16924704875e-05, consistent: 0.333329435843, common_shift: 0.499994153765, partial_shift: 0.166664717922}
              32: {no_reference: 1.6092596802e-05, consistent: 0.333327969134, common_shift: 0.499991953702, partial_shift: 0.166663984567}
            partial_shift:
              1: {no_reference: 0.000229346291399, consistent: 0.525411795121, common_shift: 5.19509688629e-05, partial_shift: 0.474306907619}
              2: {no_reference: 0.000330974279678, consistent: 0.0511511296658, common_shift: 8.37496115664e-05, partial_shift: 0.948434146443}
              4: {no_reference: 0.00033943251127, consistent: 0.0252327786396, common_shift: 7.85135259425e-05, partial_shift: 0.974349275323}
              8: {no_reference: 0.000207533464771, consistent: 0.0126168621695, common_shift: 3.92582342757e-05, partial_shift: 0.987136346131}
              16: {no_reference: 0.000190930787589, consistent: 0.00115159867576, common_shift: 3.59874586176e-05, partial_shift: 0.998621483078}
              32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
          failure:
            no_reference:
              1: {no_reference: 0.85842985843, consistent: 0.000378361180143, common_shift: 0.139110793899, partial_shift: 0.00208098649079}
              2: {no_reference: 0.778611945279, consistent: 0.000591682997028, common_shift: 0.217542115241, partial_shift: 0.00325425648366}
              4: {no_reference: 0.722291522292, consistent: 0.000742205285635, common_shift: 0.272884143352, partial_shift: 0.00408212907099}
              8: {no_reference: 0.993993993994, consistent: 1.60516864303e-05, common_shift: 0.00590167004421, partial_shift: 8.82842753667e-05}
              16: {no_reference: 0.996512641674, consistent: 9.32033405631e-06, common_shift: 0.0034267761547, partial_shift: 5.12618373097e-05}
              32: {no_reference: 0.99580162687, consistent: 1.12205963396e-05, common_shift: 0.0041254392542, partial_shift: 6.1713279868e-05}
            consistent:
              1: {no_reference: 3.76338869631e-07, consistent: 0.258687800224, common_shift: 0.704891192189, partial_shift: 0.0364206312474}
              2: {no_reference: 2.90569937182e-05, consistent: 0.0698846443174, common_shift: 0.860201654372, partial_shift: 0.0698846443174}
              4: {no_reference: 2.9576622776e-08, consistent: 0.0474216365751, common_shift: 0.833723476221, partial_shift: 0.118854857627}
              8: {no_reference: 9.38077766373e-06, consistent: 0.0182083068134, common_shift: 0.963574005596, partial_shift: 0.0182083068134}
              16: {no_reference: 5.78144760622e-06, consistent: 0.0819667392256, common_shift: 0.836060740101, partial_shift: 0.0819667392256}
              32: {no_reference: 1.2066811975e-07, consistent: 0.0819672032239, common_shift: 0.836065472884, partial_shift: 0.0819672032239}
            common_shift:
              1: {no_reference: 5.81053304378e-05, consistent: 1.51456262206e-05, common_shift: 0.952157573763, partial_shift: 0.0477691752801}
              2: {no_reference: 4.11448556073e-05, consistent: 1.0661252537e-05, common_shift: 0.999841581366, partial_shift: 0.00010661252537}
              4: {no_reference: 3.08169971148e-05, consistent: 7.85338776701e-06, common_shift: 0.987537303825, partial_shift: 0.01242402579}
              8: {no_reference: 1.67292270052e-05, consistent: 4.2314552723e-06, common_shift: 0.999936724765, partial_shift: 4.2314552723e-05}
              16: {no_reference: 1.16924704875e-05, consistent: 2.9495997857e-06, common_shift: 0.999955861932, partial_shift: 2.9495997857e-05}
              32: {no_reference: 1.6092596802e-05, consistent: 4.06905527649e-06, common_shift: 0.999939147795, partial_shift: 4.06905527649e-05}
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
          1: {no_reference: 0.752252252252, consistent: 0.246874435572, common_shift: 0.000436656087681, partial_shift: 0.000436656087681}
          2: {no_reference: 0.876876876877, consistent: 0.122380298851, common_shift: 0.000371412136118, partial_shift: 0.000371412136118}
          4: {no_reference: 0.923723723724, consistent: 0.0756730037007, common_shift: 0.000301636287795, partial_shift: 0.000301636287795}
          8: {no_reference: 0.993993993994, consistent: 0.00529941706412, common_shift: 0.000353294470942, partial_shift: 0.000353294470942}
          16: {no_reference: 0.996512641674, consistent: 0.00307708087594, common_shift: 0.000205138725063, partial_shift: 0.000205138725063}
          32: {no_reference: 0.99580162687, consistent: 0.00370444687978, common_shift: 0.000246963125318, partial_shift: 0.000246963125318}
        consistent:
          1: {no_reference: 4.46902407687e-06, consistent: 0.986358322824, common_shift: 2.82920315937e-07, partial_shift: 0.0136369252314}
          2: {no_reference: 0.000635621737585, consistent: 0.99615586274, common_shift: 1.46358141719e-07, partial_shift: 0.00320836916421}
          4: {no_reference: 1.22373276736e-06, consistent: 0.997964478281, common_shift: 7.73431778712e-08, partial_shift: 0.00203422064328}
          8: {no_reference: 0.000739908838227, consistent: 0.996477728228, common_shift: 0.000185468283096, partial_shift: 0.0025968946508}
          16: {no_reference: 0.000833973817198, consistent: 0.998540022613, common_shift: 2.38003998206e-08, partial_shift: 0.000625979769206}
          32: {no_reference: 6.80115689942e-05, consistent: 0.999863849667, common_shift: 1.54759828808e-08, partial_shift: 6.81232883278e-05}
        common_shift:
          1: {no_reference: 5.81053304378e-05, consistent: 0.266600390885, common_shift: 0.600041308342, partial_shift: 0.133300195443}
          2: {no_reference: 4.11448556073e-05, consistent: 0.388908148835, common_shift: 0.499979427572, partial_shift: 0.111071278737}
          4: {no_reference: 3.08169971148e-05, consistent: 0.333323061001, common_shift: 0.499984591501, partial_shift: 0.1666615305}
          8: {no_reference: 1.67292270052e-05, consistent: 0.333327756924, common_shift: 0.499991635386, partial_shift: 0.166663878462}
          16: {no_reference: 1.16924704875e-05, consistent: 0.333329435843, common_shift: 0.499994153765, partial_shift: 0.166664717922}
          32: {no_reference: 1.6092596802e-05, consistent: 0.333327969134, common_shift: 0.499991953702, partial_shift: 0.166663984567}
        partial_shift:
          1: {no_reference: 0.000516029155647, consistent: 0.339091944035, common_shift: 0.000181843287889, partial_shift: 0.660210183521}
          2: {no_reference: 0.000537833204477, consistent: 0.115100626319, common_shift: 0.000188453956115, partial_shift: 0.884173086521}
          4: {no_reference: 0.000509148766905, consistent: 0.050469841146, common_shift: 0.000157040381431, partial_shift: 0.948863969706}
          8: {no_reference: 0.000415066929542, consistent: 0.0378532054733, common_shift: 0.000117782851916, partial_shift: 0.961613944745}
          16: {no_reference: 0.000381861575179, consistent: 0.00345501594492, common_shift: 0.000107969248279, partial_shift: 0.996055153232}
          32: {no_reference: 0.000812471436551, consistent: 0.00771209209119, common_shift: 0.00024100287785, partial_shift: 0.991234433594}
      failure:
        no_reference:
          1: {no_reference: 0.752252252252, consistent: 0.00066213206525, common_shift: 0.243443889324, partial_shift: 0.00364172635888}
          2: {no_reference: 0.876876876877, consistent: 0.000329059571821, common_shift: 0.120984235906, partial_shift: 0.00180982764502}
          4: {no_reference: 0.923723723724, consistent: 0.000203856417665, common_shift: 0.0749512095615, partial_shift: 0.00112121029716}
          8: {no_reference: 0.993993993994, consistent: 1.60516864303e-05, common_shift: 0.00590167004421, partial_shift: 8.82842753667e-05}
          16: {no_reference: 0.996512641674, consistent: 9.32033405631e-06, common_shift: 0.0034267761547, partial_shift: 5.12618373097e-05}
          32: {no_reference: 0.99580162687, consistent: 1.12205963396e-05, common_shift: 0.0041254392542, partial_shift: 6.1713279868e-05}
        consistent:
          1: {no_reference: 4.46902407687e-06, consistent: 0.258686741496, common_shift: 0.70488830729, partial_shift: 0.0364204821892}
          2: {no_reference: 0.000635621737585, consistent: 0.0698422535242, common_shift: 0.859679871214, partial_shift: 0.0698422535242}
          4: {no_reference: 1.22373276736e-06, consistent: 0.0474215799463, common_shift: 0.833722480625, partial_shift: 0.118854715696}
          8: {no_reference: 0.000739908838227, consistent: 0.0181950050095, common_shift: 0.962870081143, partial_shift: 0.0181950050095}
          16: {no_reference: 0.000833973817198, consistent: 0.0818988546051, common_shift: 0.835368316973, partial_shift: 0.0818988546051}
          32: {no_reference: 6.80115689942e-05, consistent: 0.081961638396, common_shift: 0.836008711639, partial_shift: 0.081961638396}
        common_shift:
          1: {no_reference: 5.81053304378e-05, consistent: 1.51456262206e-05, common_shift: 0.952157573763, partial_shift: 0.0477691752801}
          2: {no_reference: 4.11448556073e-05, consistent: 1.0661252537e-05, common_shift: 0.999841581366, partial_shift: 0.00010661252537}
          4: {no_reference: 3.08169971148e-05, consistent: 7.85338776701e-06, common_shift: 0.987537303825, partial_shift: 0.01242402579}
          8: {no_reference: 1.67292270052e-05, consistent: 4.2314552723e-06, common_shift: 0.999936724765, partial_shift: 4.2314552723e-05}
          16: {no_reference: 1.16924704875e-05, consistent: 2.9495997857e-06, common_shift: 0.999955861932, partial_shift: 2.9495997857e-05}
          32: {no_reference: 1.6092596802e-05, consistent: 4.06905527649e-06, common_shift: 0.999939147795, partial_shift: 4.06905527649e-05}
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
      success: {no_reference: 0.277901189438, as_expected: 0.661079723184, displaced: 0.00418874942565, gone: 0.0374907927317, all_shifted: 0.0193395452205}
      failure: {no_reference: 0.277901189438, as_expected: 0.197748836687, displaced: 0.208793319587, gone: 0.31503072653, all_shifted: 0.000525927757146}
    detection:  # P(the check that found the failure | latent at the failed action)
      success: {effect: 0.0408163265306, pose: 0.34693877551, held: 0.183673469388, grip: 0.102040816327, still: 0.0408163265306, seen: 0.285714285714}
      failure: {effect: 0.0232558139535, pose: 0.0232558139535, held: 0.325581395349, grip: 0.0232558139535, still: 0.418604651163, seen: 0.186046511628}
    by_action:  # the emissions within these actions
      move-to-obj:
        onset: 0.045756995716
        evidence_weight: 1
        cpt:
          success: {no_reference: 0.00027709760638, as_expected: 0.974456120485, displaced: 0.000409159177931, gone: 0.0199634469996, all_shifted: 0.00489417573098}
          failure: {no_reference: 0.00027709760638, as_expected: 0.406556343626, displaced: 0.476251762071, gone: 0.116901757147, all_shifted: 1.30395500069e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.996534989977, as_expected: 0.00248942467659, displaced: 6.72817480159e-05, gone: 0.000874662724207, all_shifted: 3.3640874008e-05}
              2: {no_reference: 0.998226825857, as_expected: 0.00127393093779, displaced: 3.44305658861e-05, gone: 0.000447597356519, all_shifted: 1.7215282943e-05}
              4: {no_reference: 0.975461678927, as_expected: 0.0245219442817, displaced: 1.12943387195e-06, gone: 1.46826403354e-05, all_shifted: 5.64716935977e-07}
              8: {no_reference: 0.971533104994, as_expected: 0.0237172401875, displaced: 8.74194543458e-07, gone: 0.00474834352694, all_shifted: 4.37097271729e-07}
              16: {no_reference: 0.990378571041, as_expected: 0.00370874736014, displaced: 4.76827223641e-07, gone: 0.00591196635849, all_shifted: 2.3841361182e-07}
              32: {no_reference: 0.998422496841, as_expected: 2.45883585914e-05, displaced: 0.000515090824358, gone: 0.00103749170127, all_shifted: 3.32275116101e-07}
            as_expected:
              1: {no_reference: 4.42987667309e-05, as_expected: 0.864803429859, displaced: 0.000110492458068, gone: 0.129811418004, all_shifted: 0.00523036091195}
              2: {no_reference: 0.000206066481741, as_expected: 0.958119971121, displaced: 8.93033133042e-06, gone: 0.0400745214711, all_shifted: 0.00159051059445}
              4: {no_reference: 2.79940226022e-05, as_expected: 0.969006392424, displaced: 0.000910707348146, gone: 0.0246054468008, all_shifted: 0.0054494594047}
              8: {no_reference: 0.000149852700445, as_expected: 0.996461042564, displaced: 1.37221050265e-06, gone: 0.00226010956358, all_shifted: 0.0011276229613}
              16: {no_reference: 1.54967822997e-05, as_expected: 0.99998255716, displaced: 9.59131960707e-07, gone: 9.85771815082e-07, all_shifted: 1.15347823066e-09}
              32: {no_reference: 6.9716994593e-08, as_expected: 0.999980212014, displaced: 2.11129429261e-09, gone: 1.97141426595e-05, all_shifted: 2.01532637021e-09}
            displaced:
              1: {no_reference: 0.0187215382021, as_expected: 0.328835676154, displaced: 0.483202849234, gone: 0.000803428169814, all_shifted: 0.16843650824}
              2: {no_reference: 0.00581065759637, as_expected: 0.0889614269779, displaced: 0.901657834828, gone: 0.00119002686578, all_shifted: 0.00238005373156}
              4: {no_reference: 0.00297015357867, as_expected: 0.0560450899107, displaced: 0.937398093185, gone: 0.00119555444185, all_shifted: 0.0023911088837}
              8: {no_reference: 0.00339816677845, as_expected: 0.0430646247, displaced: 0.950781243453, gone: 0.000918655022745, all_shifted: 0.00183731004549}
              16: {no_reference: 0.000801068090788, as_expected: 0.0206900224901, displaced: 0.975242063763, gone: 0.00108894855211, all_shifted: 0.00217789710422}
              32: {no_reference: 0.00349854227405, as_expected: 0.138200932093, displaced: 0.836479325828, gone: 0.00727373326807, all_shifted: 0.0145474665361}
            gone:
              1: {no_reference: 0.00134022180871, as_expected: 0.769390204311, displaced: 2.26654332153e-07, gone: 0.20922100449, all_shifted: 0.0200483427361}
              2: {no_reference: 0.000415737548359, as_expected: 0.54192011619, displaced: 1.13912091481e-06, gone: 0.435403346854, all_shifted: 0.0222596602871}
              4: {no_reference: 0.00606462230924, as_expected: 0.586587030018, displaced: 1.50080416147e-05, gone: 0.39962832174, all_shifted: 0.00770501789115}
              8: {no_reference: 0.000470988356672, as_expected: 0.0861355066123, displaced: 4.8747258237e-05, gone: 0.876268132373, all_shifted: 0.0370766253996}
              16: {no_reference: 0.000428695524644, as_expected: 0.0390767552655, displaced: 7.35908762062e-05, gone: 0.959022731686, all_shifted: 0.00139822664792}
              32: {no_reference: 0.00223468943698, as_expected: 0.433207996655, displaced: 0.000815834268653, gone: 0.548240628535, all_shifted: 0.0155008511044}
            all_shifted:
              1: {no_reference: 0.000184300542581, as_expected: 0.0157431454331, displaced: 6.17148604801e-05, gone: 0.0535543118487, all_shifted: 0.930456527315}
              2: {no_reference: 0.000148126203525, as_expected: 0.0595263418317, displaced: 4.94515259248e-05, gone: 0.00649285896024, all_shifted: 0.933783221479}
              4: {no_reference: 0.000286911114937, as_expected: 0.000831422460982, displaced: 0.000151167720179, gone: 0.048145952949, all_shifted: 0.950584545755}
              8: {no_reference: 0.000188444578449, as_expected: 0.0188284189184, displaced: 0.00619471430854, gone: 0.0189261293156, all_shifted: 0.955862292879}
              16: {no_reference: 0.000175951015237, as_expected: 0.000500768727356, displaced: 9.10488595192e-05, gone: 0.000591817586875, all_shifted: 0.998640413811}
              32: {no_reference: 0.000475330354596, as_expected: 0.00142134785122, displaced: 0.000258426882039, gone: 0.00167977473325, all_shifted: 0.996165120179}
          failure:
            no_reference:
              1: {no_reference: 0.996534989977, as_expected: 3.3252960344e-05, displaced: 5.8192680602e-05, gone: 0.00336525114179, all_shifted: 8.313240086e-06}
              2: {no_reference: 0.998226825857, as_expected: 1.70167731338e-05, displaced: 0.00169234447075, gone: 5.95587059682e-05, all_shifted: 4.25419328345e-06}
              4: {no_reference: 0.975461678927, as_expected: 0.0119957064775, displaced: 0.000212686490265, gone: 0.0122995443207, all_shifted: 3.03837843236e-05}
              8: {no_reference: 0.971533104994, as_expected: 0.00379816448319, displaced: 0.00759149431195, gone: 0.0170724015566, all_shifted: 4.8346544278e-06}
              16: {no_reference: 0.990378571041, as_expected: 4.76536958696e-05, displaced: 0.00473923393593, gone: 0.0048226279037, all_shifted: 1.19134239674e-05}
              32: {no_reference: 0.998422496841, as_expected: 1.51389605382e-05, displaced: 2.64931809418e-05, gone: 0.00153208627772, all_shifted: 3.78474013455e-06}
            as_expected:
              1: {no_reference: 4.42987667309e-05, as_expected: 0.959519767026, displaced: 0.00683696535616, gone: 0.0332191374422, all_shifted: 0.000379831408676}
              2: {no_reference: 0.000206066481741, as_expected: 0.973833831034, displaced: 0.0135416082562, gone: 0.0122781049745, all_shifted: 0.000140389253527}
              4: {no_reference: 2.79940226022e-05, as_expected: 0.811209567647, displaced: 0.152302633371, gone: 0.0364376571121, all_shifted: 2.21478465851e-05}
              8: {no_reference: 0.000149852700445, as_expected: 0.852426276432, displaced: 0.120538615957, gone: 0.0268750866041, all_shifted: 1.01683063484e-05}
              16: {no_reference: 1.54967822997e-05, as_expected: 0.999196525455, displaced: 0.000506557133199, gone: 0.0002532785666, all_shifted: 2.81420629555e-05}
              32: {no_reference: 6.9716994593e-08, as_expected: 0.982971629781, displaced: 0.0109467646084, gone: 0.00547338230422, all_shifted: 0.000608153589357}
            displaced:
              1: {no_reference: 0.0187215382021, as_expected: 0.000192157723284, displaced: 0.94942943636, gone: 0.0315607888534, all_shifted: 9.60788616421e-05}
              2: {no_reference: 0.00581065759637, as_expected: 0.00484268663792, displaced: 0.918452984934, gone: 0.070832465592, all_shifted: 6.12052393065e-05}
              4: {no_reference: 0.00297015357867, as_expected: 5.20594272361e-05, displaced: 0.992416231018, gone: 0.0045355262624, all_shifted: 2.60297136181e-05}
              8: {no_reference: 0.00339816677845, as_expected: 3.15841172669e-05, displaced: 0.939005593442, gone: 0.0575488636032, all_shifted: 1.57920586335e-05}
              16: {no_reference: 0.000801068090788, as_expected: 0.000116731790849, displaced: 0.713255893683, gone: 0.28576794054, all_shifted: 5.83658954247e-05}
              32: {no_reference: 0.00349854227405, as_expected: 0.000588468612326, displaced: 0.989734068684, gone: 0.00588468612326, all_shifted: 0.000294234306163}
            gone:
              1: {no_reference: 0.00134022180871, as_expected: 0.00778240720731, displaced: 0.0935110278574, gone: 0.897300168269, all_shifted: 6.61748572333e-05}
              2: {no_reference: 0.000415737548359, as_expected: 0.0892357758902, displaced: 0.0348537931688, gone: 0.875444946472, all_shifted: 4.97469206714e-05}
              4: {no_reference: 0.00606462230924, as_expected: 0.000265636362788, displaced: 0.0315939975223, gone: 0.961987198351, all_shifted: 8.85454542628e-05}
              8: {no_reference: 0.000470988356672, as_expected: 0.00018696183887, displaced: 0.00795233999879, gone: 0.991327389193, all_shifted: 6.23206129568e-05}
              16: {no_reference: 0.000428695524644, as_expected: 0.000137753580878, displaced: 0.000596932183805, gone: 0.99879070085, all_shifted: 4.59178602927e-05}
              32: {no_reference: 0.00223468943698, as_expected: 0.000622651644762, displaced: 0.0026981571273, gone: 0.994236951243, all_shifted: 0.000207550548254}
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
          success: {no_reference: 0.311643523759, as_expected: 0.474916287636, displaced: 0.0179582804306, gone: 0.0568957693153, all_shifted: 0.138586138859}
          failure: {no_reference: 0.311643523759, as_expected: 0.147309723772, displaced: 0.16790348336, gone: 0.373141467287, all_shifted: 1.80182160056e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.999631381912, as_expected: 0.000264832412403, displaced: 7.15763276765e-06, gone: 9.30492259795e-05, all_shifted: 3.57881638383e-06}
              2: {no_reference: 0.994282405947, as_expected: 0.00410778601864, displaced: 0.000111021243747, gone: 0.00144327616871, all_shifted: 5.55106218736e-05}
              4: {no_reference: 0.993376450706, as_expected: 0.006623066203, displaced: 3.3316633391e-08, gone: 4.33116234083e-07, all_shifted: 1.66583166955e-08}
              8: {no_reference: 0.945036898457, as_expected: 0.0356492858813, displaced: 1.40145566318e-08, gone: 0.0193137946396, all_shifted: 7.00727831588e-09}
              16: {no_reference: 0.992020066264, as_expected: 0.00775484793449, displaced: 1.81520070114e-08, gone: 0.000225058573567, all_shifted: 9.07600350569e-09}
              32: {no_reference: 0.999941137942, as_expected: 9.1747606684e-07, displaced: 1.92198068789e-05, gone: 3.87123769129e-05, all_shifted: 1.23983252276e-08}
            as_expected:
              1: {no_reference: 0.00840797616991, as_expected: 0.86859004028, displaced: 0.0671519277966, gone: 0.0557689848931, all_shifted: 8.10708601908e-05}
              2: {no_reference: 0.00572178222587, as_expected: 0.957128915353, displaced: 0.0115985886095, gone: 0.0139357975334, all_shifted: 0.0116149162778}
              4: {no_reference: 9.06206503095e-05, as_expected: 0.976347983564, displaced: 0.00329637960272, gone: 0.0103759385725, all_shifted: 0.00988907761077}
              8: {no_reference: 0.00211516831497, as_expected: 0.986650089491, displaced: 0.00372894930813, gone: 4.33688644036e-05, all_shifted: 0.00746242402173}
              16: {no_reference: 7.43932610961e-05, as_expected: 0.99684336815, displaced: 0.00154104684573, gone: 0.00154118572947, all_shifted: 6.0135226611e-09}
              32: {no_reference: 5.15201039465e-07, as_expected: 0.999842200823, displaced: 1.68408674841e-08, gone: 0.000157251059341, all_shifted: 1.60753735076e-08}
            displaced:
              1: {no_reference: 0.0548153145556, as_expected: 0.49072447112, displaced: 0.446258324258, gone: 0.000265623252014, all_shifted: 0.00793626681453}
              2: {no_reference: 0.00268184196756, as_expected: 0.133324131489, displaced: 0.862872110371, gone: 0.000373972057449, all_shifted: 0.000747944114898}
              4: {no_reference: 0.00148507678934, as_expected: 0.0581481701698, displaced: 0.939556773197, gone: 0.000269993281376, all_shifted: 0.000539986562752}
              8: {no_reference: 0.00193566462064, as_expected: 0.0528018743124, displaced: 0.944669663468, gone: 0.00019759919957, all_shifted: 0.000395198399139}
              16: {no_reference: 0.000200267022697, as_expected: 0.00646239015858, displaced: 0.992316965425, gone: 0.00034012579782, all_shifted: 0.00068025159564}
              32: {no_reference: 0.000713988219194, as_expected: 0.138587111123, displaced: 0.838816725217, gone: 0.00729405848015, all_shifted: 0.0145881169603}
            gone:
              1: {no_reference: 0.00317824028922, as_expected: 0.210476668061, displaced: 9.37660157547e-07, gone: 0.64936020003, all_shifted: 0.13698395396}
              2: {no_reference: 0.000249442529015, as_expected: 0.133697542053, displaced: 1.21528550911e-06, gone: 0.775635286022, all_shifted: 0.090416514111}
              4: {no_reference: 0.000532703310947, as_expected: 0.0490647601711, displaced: 2.18588780121e-06, gone: 0.912907798979, all_shifted: 0.0374925516512}
              8: {no_reference: 2.22164319185e-05, as_expected: 0.0198707297628, displaced: 3.38526178234e-06, gone: 0.935861772068, all_shifted: 0.0442418964756}
              16: {no_reference: 1.74977765161e-05, as_expected: 0.0035525085867, displaced: 6.69022332711e-06, gone: 0.99629618917, all_shifted: 0.000127114243215}
              32: {no_reference: 0.000475465837654, as_expected: 0.433971813279, displaced: 0.00081727271804, gone: 0.549207266523, all_shifted: 0.0155281816428}
            all_shifted:
              1: {no_reference: 0.00010587477978, as_expected: 0.103480265715, displaced: 3.23276262331e-05, gone: 0.0280529480769, all_shifted: 0.868328583802}
              2: {no_reference: 5.21571139174e-05, as_expected: 0.0331900026647, displaced: 1.49857821838e-05, gone: 0.0322698947898, all_shifted: 0.934472959649}
              4: {no_reference: 2.58478481925e-05, as_expected: 3.92175576629e-05, displaced: 7.13046502962e-06, gone: 0.0494402379993, all_shifted: 0.95048756613}
              8: {no_reference: 1.11505667722e-05, as_expected: 0.018866618108, displaced: 0.00628639023649, gone: 0.0188695970674, all_shifted: 0.955966244021}
              16: {no_reference: 9.7210505656e-06, as_expected: 1.42263171163e-05, displaced: 2.58660311205e-06, gone: 1.68129202283e-05, all_shifted: 0.999956653109}
              32: {no_reference: 7.09448290442e-05, as_expected: 0.000114621088453, displaced: 2.08401979006e-05, gone: 0.000135461286354, all_shifted: 0.999658132598}
          failure:
            no_reference:
              1: {no_reference: 0.999631381912, as_expected: 3.53754897277e-06, displaced: 6.19071070234e-06, gone: 0.000358005440616, all_shifted: 8.84387243191e-07}
              2: {no_reference: 0.994282405947, as_expected: 4.82199882536e-07, displaced: 0.00571530360354, gone: 1.68769958888e-06, all_shifted: 1.20549970634e-07}
              4: {no_reference: 0.993376450706, as_expected: 0.00625356066305, displaced: 6.27393776593e-06, gone: 0.000362818416541, all_shifted: 8.96276823704e-07}
              8: {no_reference: 0.945036898457, as_expected: 0.00426156373892, displaced: 0.0168873092491, gone: 0.0338141274587, all_shifted: 1.01096042999e-07}
              16: {no_reference: 0.992020066264, as_expected: 9.28353129092e-07, displaced: 0.00398857433834, gone: 0.00399019895632, all_shifted: 2.32088282273e-07}
              32: {no_reference: 0.999941137942, as_expected: 5.64886587246e-07, displaced: 9.8855152768e-07, gone: 5.71673984224e-05, all_shifted: 1.41221646811e-07}
            as_expected:
              1: {no_reference: 0.00840797616991, as_expected: 0.909545895567, displaced: 0.00338804976883, gone: 0.0784698535066, all_shifted: 0.000188224987157}
              2: {no_reference: 0.00572178222587, as_expected: 0.982957322701, displaced: 0.00590533593945, gone: 0.00535433703311, all_shifted: 6.12221007047e-05}
              4: {no_reference: 9.06206503095e-05, as_expected: 0.989433961959, displaced: 0.00921318190522, gone: 0.00124796609907, all_shifted: 1.42693868019e-05}
              8: {no_reference: 0.00211516831497, as_expected: 0.990693050247, displaced: 0.00443099067229, gone: 0.00275392804235, all_shifted: 6.86272348347e-06}
              16: {no_reference: 7.43932610961e-05, as_expected: 0.999615808549, displaced: 0.000199155979296, gone: 9.95779896478e-05, all_shifted: 1.1064221072e-05}
              32: {no_reference: 5.15201039465e-07, as_expected: 0.995945173427, displaced: 0.00260634302504, gone: 0.00130317151252, all_shifted: 0.000144796834724}
            displaced:
              1: {no_reference: 0.0548153145556, as_expected: 0.000125641038304, displaced: 0.837622600681, gone: 0.107373623206, all_shifted: 6.28205191522e-05}
              2: {no_reference: 0.00268184196756, as_expected: 0.0329308579252, displaced: 0.895379021771, gone: 0.0689748476889, all_shifted: 3.34306472004e-05}
              4: {no_reference: 0.00148507678934, as_expected: 3.2847786149e-05, displaced: 0.952142485262, gone: 0.0463231662695, all_shifted: 1.64238930745e-05}
              8: {no_reference: 0.00193566462064, as_expected: 2.25808346573e-05, displaced: 0.939039378669, gone: 0.0589910854586, all_shifted: 1.12904173286e-05}
              16: {no_reference: 0.000200267022697, as_expected: 2.73642693429e-05, displaced: 0.995264264428, gone: 0.00449442214497, all_shifted: 1.36821346714e-05}
              32: {no_reference: 0.000713988219194, as_expected: 6.6850264903e-05, displaced: 0.998517233734, gone: 0.00066850264903, all_shifted: 3.34251324515e-05}
            gone:
              1: {no_reference: 0.00317824028922, as_expected: 0.0333531178075, displaced: 0.0365785471128, gone: 0.926864209286, all_shifted: 2.58855045063e-05}
              2: {no_reference: 0.000249442529015, as_expected: 0.00127563028436, displaced: 0.0621437647849, gone: 0.936320315546, all_shifted: 1.08468562106e-05}
              4: {no_reference: 0.000532703310947, as_expected: 1.42538306248e-05, displaced: 0.0231983430265, gone: 0.976249948555, all_shifted: 4.75127687492e-06}
              8: {no_reference: 2.22164319185e-05, as_expected: 6.67717250414e-06, displaced: 0.00742682921392, gone: 0.992542051457, all_shifted: 2.22572416805e-06}
              16: {no_reference: 1.74977765161e-05, as_expected: 3.62507169865e-06, displaced: 1.57086440275e-05, gone: 0.999961960151, all_shifted: 1.20835723288e-06}
              32: {no_reference: 0.000475465837654, as_expected: 7.41096675318e-05, displaced: 0.000321141892638, gone: 0.99910457938, all_shifted: 2.47032225106e-05}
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
          success: {no_reference: 0.546355868079, as_expected: 0.450892960481, displaced: 0.00224720028277, gone: 0.000496216273879, all_shifted: 7.75488361143e-06}
          failure: {no_reference: 0.546355868079, as_expected: 0.256085887905, displaced: 0.12146997939, gone: 0.0760794026107, all_shifted: 8.86201490168e-06}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.993613270986, as_expected: 0.00458852375746, displaced: 0.000124014155607, gone: 0.00161218402289, all_shifted: 6.20070778035e-05}
              2: {no_reference: 0.999942984754, as_expected: 4.0962409575e-05, displaced: 1.10709215068e-06, gone: 1.43921979588e-05, all_shifted: 5.53546075338e-07}
              4: {no_reference: 0.999597071904, as_expected: 0.000402659183608, displaced: 1.85457121831e-08, gone: 2.41094258381e-07, all_shifted: 9.27285609157e-09}
              8: {no_reference: 0.999763170591, as_expected: 0.000197314810212, displaced: 7.27283314025e-09, gone: 3.95036899079e-05, all_shifted: 3.63641657012e-09}
              16: {no_reference: 0.999957028008, as_expected: 1.65643026357e-05, displaced: 2.12964369648e-09, gone: 2.64044946784e-05, all_shifted: 1.06482184824e-09}
              32: {no_reference: 0.998299841223, as_expected: 6.94908194789e-08, displaced: 0.000566689229273, gone: 0.00113339911798, all_shifted: 9.39065128093e-10}
            as_expected:
              1: {no_reference: 7.68367989315e-05, as_expected: 0.99583423498, displaced: 0.000192856538362, gone: 0.0038574269838, all_shifted: 3.86446986402e-05}
              2: {no_reference: 0.000302074728916, as_expected: 0.998702841209, displaced: 1.32900848821e-05, gone: 0.000961877092768, all_shifted: 1.99168840012e-05}
              4: {no_reference: 3.73143854216e-05, as_expected: 0.999733851285, displaced: 6.66812136739e-06, gone: 0.00020218474715, all_shifted: 1.99814615363e-05}
              8: {no_reference: 0.0838072900981, as_expected: 0.916166077223, displaced: 1.96857086143e-06, gone: 1.876852932e-05, all_shifted: 5.89557910729e-06}
              16: {no_reference: 0.0242679647591, as_expected: 0.975727115538, displaced: 2.42471997818e-06, gone: 2.49206648498e-06, all_shifted: 2.91603431525e-09}
              32: {no_reference: 9.29711322031e-08, as_expected: 0.997359211264, displaced: 2.81781888605e-09, gone: 0.0026406902572, all_shifted: 2.68973620941e-09}
            displaced:
              1: {no_reference: 0.0705936920223, as_expected: 0.311452827718, displaced: 0.594456705237, gone: 0.000760957504014, all_shifted: 0.0227358175182}
              2: {no_reference: 0.0517934446506, as_expected: 0.063448611528, displaced: 0.882211709294, gone: 0.00084874484234, all_shifted: 0.00169748968468}
              4: {no_reference: 0.042345585449, as_expected: 0.0297715243614, displaced: 0.925977630786, gone: 0.000635086467836, all_shifted: 0.00127017293567}
              8: {no_reference: 0.0978598865923, as_expected: 0.0148514557791, displaced: 0.8863382234, gone: 0.000316811409401, all_shifted: 0.000633622818801}
              16: {no_reference: 0.00084322956925, as_expected: 0.00738136735343, displaced: 0.990609924022, gone: 0.000388493018602, all_shifted: 0.000776986037203}
              32: {no_reference: 0.00349854227405, as_expected: 0.138200932093, displaced: 0.836479325828, gone: 0.00727373326807, all_shifted: 0.0145474665361}
            gone:
              1: {no_reference: 0.191930764557, as_expected: 0.617179897709, displaced: 3.15449136829e-06, gone: 0.184588018826, all_shifted: 0.00629816441725}
              2: {no_reference: 0.060290838406, as_expected: 0.379880152751, displaced: 1.03035508414e-05, gone: 0.54688793894, all_shifted: 0.0129307663522}
              4: {no_reference: 0.122284711178, as_expected: 0.300452280772, displaced: 2.12682518462e-05, gone: 0.566322776139, all_shifted: 0.0109189636593}
              8: {no_reference: 0.000470988356672, as_expected: 0.0861355066123, displaced: 4.8747258237e-05, gone: 0.876268132373, all_shifted: 0.0370766253996}
              16: {no_reference: 0.000428695524644, as_expected: 0.0390767552655, displaced: 7.35908762062e-05, gone: 0.959022731686, all_shifted: 0.00139822664792}
              32: {no_reference: 0.00223468943698, as_expected: 0.433207996655, displaced: 0.000815834268653, gone: 0.548240628535, all_shifted: 0.0155008511044}
            all_shifted:
              1: {no_reference: 0.000497611464968, as_expected: 0.0692747733145, displaced: 0.000271564725616, gone: 0.0356557543783, all_shifted: 0.894300296117}
              2: {no_reference: 0.000370315508814, as_expected: 0.0381185954028, displaced: 0.000197817092927, gone: 0.0259728786985, all_shifted: 0.935340393297}
              4: {no_reference: 0.000286911114937, as_expected: 0.000831422460982, displaced: 0.000151167720179, gone: 0.048145952949, all_shifted: 0.950584545755}
              8: {no_reference: 0.000188444578449, as_expected: 0.0188284189184, displaced: 0.00619471430854, gone: 0.0189261293156, all_shifted: 0.955862292879}
              16: {no_reference: 0.000175951015237, as_expected: 0.000500768727356, displaced: 9.10488595192e-05, gone: 0.000591817586875, all_shifted: 0.998640413811}
              32: {no_reference: 0.000475330354596, as_expected: 0.00142134785122, displaced: 0.000258426882039, gone: 0.00167977473325, all_shifted: 0.996165120179}
          failure:
            no_reference:
              1: {no_reference: 0.993613270986, as_expected: 1.04380427179e-06, displaced: 1.82665747564e-06, gone: 0.00638359760094, all_shifted: 2.60951067948e-07}
              2: {no_reference: 0.999942984754, as_expected: 5.47163123273e-07, displaced: 5.44162209244e-05, gone: 1.91507093146e-06, all_shifted: 1.36790780818e-07}
              4: {no_reference: 0.999597071904, as_expected: 0.000196973833785, displaced: 3.49238900271e-06, gone: 0.000201962960932, all_shifted: 4.98912714673e-07}
              8: {no_reference: 0.999763170591, as_expected: 3.15987061829e-05, displaced: 6.31571906152e-05, gone: 0.000142033290821, all_shifted: 4.02217506473e-08}
              16: {no_reference: 0.999957028008, as_expected: 2.12834729207e-07, displaced: 2.1166743796e-05, gone: 2.15392045721e-05, all_shifted: 5.32086823018e-08}
              32: {no_reference: 0.998299841223, as_expected: 1.27686057384e-07, displaced: 2.23450600422e-07, gone: 0.00169977571896, all_shifted: 3.1921514346e-08}
            as_expected:
              1: {no_reference: 7.68367989315e-05, as_expected: 0.945990806127, displaced: 0.00911895976005, gone: 0.0443067884388, all_shifted: 0.000506608875558}
              2: {no_reference: 0.000302074728916, as_expected: 0.907581617966, displaced: 0.0823725469691, gone: 0.00963360855646, all_shifted: 0.000110151779678}
              4: {no_reference: 3.73143854216e-05, as_expected: 0.872158962443, displaced: 0.126180598969, gone: 0.00160477502193, all_shifted: 1.8349180747e-05}
              8: {no_reference: 0.0838072900981, as_expected: 0.750969633539, displaced: 0.0584514932449, gone: 0.106760187143, all_shifted: 1.13959757427e-05}
              16: {no_reference: 0.0242679647591, as_expected: 0.974760552317, displaced: 0.000624524736523, gone: 0.000312262368261, all_shifted: 3.46958186957e-05}
              32: {no_reference: 9.29711322031e-08, as_expected: 0.982971606923, displaced: 0.0109467643539, gone: 0.00547338217694, all_shifted: 0.000608153575215}
            displaced:
              1: {no_reference: 0.0705936920223, as_expected: 0.000228294376391, displaced: 0.812764947937, gone: 0.116298918476, all_shifted: 0.000114147188196}
              2: {no_reference: 0.0517934446506, as_expected: 0.00640470946478, displaced: 0.92137350995, gone: 0.0203473887655, all_shifted: 8.0947169369e-05}
              4: {no_reference: 0.042345585449, as_expected: 9.07598867554e-05, displaced: 0.949611083424, gone: 0.00790719129668, all_shifted: 4.53799433777e-05}
              8: {no_reference: 0.0978598865923, as_expected: 0.000164862479955, displaced: 0.862100576343, gone: 0.039792243345, all_shifted: 8.24312399775e-05}
              16: {no_reference: 0.00084322956925, as_expected: 0.000350555220825, displaced: 0.941054280691, gone: 0.0575766569088, all_shifted: 0.000175277610413}
              32: {no_reference: 0.00349854227405, as_expected: 0.000588468612326, displaced: 0.989734068684, gone: 0.00588468612326, all_shifted: 0.000294234306163}
            gone:
              1: {no_reference: 0.191930764557, as_expected: 0.00913092756739, displaced: 0.0188053456878, gone: 0.780055320681, all_shifted: 7.76415075802e-05}
              2: {no_reference: 0.060290838406, as_expected: 0.00600054687174, displaced: 0.035748163937, gone: 0.897909427327, all_shifted: 5.10234586781e-05}
              4: {no_reference: 0.122284711178, as_expected: 0.000116823675937, displaced: 0.102013553897, gone: 0.775545970024, all_shifted: 3.89412253124e-05}
              8: {no_reference: 0.000470988356672, as_expected: 0.00018696183887, displaced: 0.00795233999879, gone: 0.991327389193, all_shifted: 6.23206129568e-05}
              16: {no_reference: 0.000428695524644, as_expected: 0.000137753580878, displaced: 0.000596932183805, gone: 0.99879070085, all_shifted: 4.59178602927e-05}
              32: {no_reference: 0.00223468943698, as_expected: 0.000622651644762, displaced: 0.0026981571273, gone: 0.994236951243, all_shifted: 0.000207550548254}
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
          success: {no_reference: 0.15810394794, as_expected: 0.720585654249, displaced: 0.00432367398504, gone: 0.116972797233, all_shifted: 1.39265922579e-05}
          failure: {no_reference: 0.15810394794, as_expected: 0.118325313914, displaced: 0.455301562065, gone: 0.268217219807, all_shifted: 5.19562741823e-05}
        next:  # P(symbol | previous symbol, the run it ends, latent)
          success:
            no_reference:
              1: {no_reference: 0.999619229668, as_expected: 0.000273563151274, displaced: 7.39359868307e-06, gone: 9.61167828799e-05, all_shifted: 3.69679934153e-06}
              2: {no_reference: 0.999895695639, as_expected: 7.49371139873e-05, displaced: 2.02532740506e-06, gone: 2.63292562658e-05, all_shifted: 1.01266370253e-06}
              4: {no_reference: 0.905848722631, as_expected: 0.0941509931245, displaced: 1.96030768803e-08, gone: 2.54839999444e-07, all_shifted: 9.80153844017e-09}
              8: {no_reference: 0.900420916241, as_expected: 0.0955244119374, displaced: 1.73117360584e-08, gone: 0.00405464585437, all_shifted: 8.65586802922e-09}
              16: {no_reference: 0.920832131579, as_expected: 0.0285043049273, displaced: 7.53537875791e-09, gone: 0.050663552191, all_shifted: 3.76768937895e-09}
              32: {no_reference: 0.998422496841, as_expected: 2.45883585914e-05, displaced: 0.000515090824358, gone: 0.00103749170127, all_shifted: 3.32275116101e-07}
            as_expected:
              1: {no_reference: 0.00207202671397, as_expected: 0.688854243104, displaced: 0.00627310019506, gone: 0.302783099642, all_shifted: 1.7530344974e-05}
              2: {no_reference: 0.0413826706274, as_expected: 0.744395623503, displaced: 1.02429410393e-05, gone: 0.214196112577, all_shifted: 1.53503510566e-05}
              4: {no_reference: 0.0160993176963, as_expected: 0.872041236286, displaced: 0.00180854933407, gone: 0.110021603327, all_shifted: 2.92933568181e-05}
              8: {no_reference: 0.0144891967174, as_expected: 0.958761911228, displaced: 4.34641563433e-06, gone: 0.0267315287659, all_shifted: 1.30168731578e-05}
              16: {no_reference: 6.75612269138e-05, as_expected: 0.992222036517, displaced: 0.00385514058389, gone: 0.00385525664721, all_shifted: 5.02542211873e-09}
              32: {no_reference: 6.9819318949e-08, as_expected: 0.97889141463, displaced: 2.11440065978e-09, gone: 0.0211085114183, all_shifted: 2.01829153888e-09}
            displaced:
              1: {no_reference: 0.0196130400212, as_expected: 0.688009068692, displaced: 0.278099926797, gone: 0.000462400657542, all_shifted: 0.013815563832}
              2: {no_reference: 0.00871598639456, as_expected: 0.0759023240952, displaced: 0.912335679304, gone: 0.00101533673545, all_shifted: 0.00203067347089}
              4: {no_reference: 0.00561029009305, as_expected: 0.0309135498395, displaced: 0.961497815566, gone: 0.000659448167232, all_shifted: 0.00131889633446}
              8: {no_reference: 0.00588144250116, as_expected: 0.0163656482806, displaced: 0.976705572679, gone: 0.000349112179618, all_shifted: 0.000698224359236}
              16: {no_reference: 0.000890075656431, as_expected: 0.00794914222028, displaced: 0.989905654404, gone: 0.00041837590633, all_shifted: 0.000836751812661}
              32: {no_reference: 0.00349854227405, as_expected: 0.138200932093, displaced: 0.836479325828, gone: 0.00727373326807, all_shifted: 0.0145474665361}
            gone:
              1: {no_reference: 0.0251785143356, as_expected: 0.509753721168, displaced: 8.7656674541e-08, gone: 0.464892664109, all_shifted: 0.000175012730762}
              2: {no_reference: 8.42711246673e-05, as_expected: 0.423116439126, displaced: 1.91203174978e-07, gone: 0.576559142086, all_shifted: 0.000239956459622}
              4: {no_reference: 0.000662521764875, as_expected: 0.462117263253, displaced: 1.05406673887e-06, gone: 0.536678010825, all_shifted: 0.000541150090731}
              8: {no_reference: 0.000224280169844, as_expected: 0.276895993369, displaced: 1.52323435782e-05, gone: 0.711278942084, all_shifted: 0.0115855520337}
              16: {no_reference: 0.000428695524644, as_expected: 0.0390767552655, displaced: 7.35908762062e-05, gone: 0.959022731686, all_shifted: 0.00139822664792}
              32: {no_reference: 0.00223468943698, as_expected: 0.433207996655, displaced: 0.000815834268653, gone: 0.548240628535, all_shifted: 0.0155008511044}
            all_shifted:
              1: {no_reference: 0.000497611464968, as_expected: 0.0692747733145, displaced: 0.000271564725616, gone: 0.0356557543783, all_shifted: 0.894300296117}
              2: {no_reference: 0.000370315508814, as_expected: 0.0381185954028, displaced: 0.000197817092927, gone: 0.0259728786985, all_shifted: 0.935340393297}
              4: {no_reference: 0.000286911114937, as_expected: 0.000831422460982, displaced: 0.000151167720179, gone: 0.048145952949, all_shifted: 0.950584545755}
              8: {no_reference: 0.000188444578449, as_expected: 0.0188284189184, displaced: 0.00619471430854, gone: 0.0189261293156, all_shifted: 0.955862292879}
              16: {no_reference: 0.000175951015237, as_expected: 0.000500768727356, displaced: 9.10488595192e-05, gone: 0.000591817586875, all_shifted: 0.998640413811}
              32: {no_reference: 0.000475330354596, as_expected: 0.00142134785122, displaced: 0.000258426882039, gone: 0.00167977473325, all_shifted: 0.996165120179}
          failure:
            no_reference:
              1: {no_reference: 0.999619229668, as_expected: 3.65417146637e-06, displaced: 6.39480006615e-06, gone: 0.000369807817779, all_shifted: 9.13542866593e-07}
              2: {no_reference: 0.999895695639, as_expected: 1.00098665493e-06, displaced: 9.95496747499e-05, gone: 3.50345329225e-06, all_shifted: 2.50246663732e-07}
              4: {no_reference: 0.905848722631, as_expected: 0.00502992577127, displaced: 8.91816801779e-05, gone: 0.0890194296776, all_shifted: 1.27402400254e-05}
              8: {no_reference: 0.900420916241, as_expected: 0.0473642998505, displaced: 0.00176432311751, gone: 0.0504493371796, all_shifted: 1.12361179784e-06}
              16: {no_reference: 0.920832131579, as_expected: 0.00039210823468, displaced: 0.0389957718587, gone: 0.0396819612694, all_shifted: 9.80270586701e-05}
              32: {no_reference: 0.998422496841, as_expected: 1.51389605382e-05, displaced: 2.64931809418e-05, gone: 0.00153208627772, all_shifted: 3.78474013455e-06}
            as_expected:
              1: {no_reference: 0.00207202671397, as_expected: 0.944103229775, displaced: 0.00910076430542, gone: 0.0442183811884, all_shifted: 0.000505598016968}
              2: {no_reference: 0.0413826706274, as_expected: 0.751192639474, displaced: 0.023924993528, gone: 0.183251659954, all_shifted: 0.000248036416242}
              4: {no_reference: 0.0160993176963, as_expected: 0.890868964985, displaced: 0.0818218599428, gone: 0.0110831315849, all_shifted: 0.000126725791413}
              8: {no_reference: 0.0144891967174, as_expected: 0.822343177646, displaced: 0.143214239817, gone: 0.0199037860561, all_shifted: 4.95997636383e-05}
              16: {no_reference: 6.75612269138e-05, as_expected: 0.996134398521, displaced: 0.00244159730489, gone: 0.00122079865244, all_shifted: 0.000135644294716}
              32: {no_reference: 6.9819318949e-08, as_expected: 0.98297162968, displaced: 0.0109467646073, gone: 0.00547338230366, all_shifted: 0.000608153589295}
            displaced:
              1: {no_reference: 0.0196130400212, as_expected: 0.00032296911518, displaced: 0.815373885889, gone: 0.164528620417, all_shifted: 0.00016148455759}
              2: {no_reference: 0.00871598639456, as_expected: 0.00969477099543, displaced: 0.950666990821, gone: 0.0307997225356, all_shifted: 0.000122529253524}
              4: {no_reference: 0.00561029009305, as_expected: 0.000167953823477, displaced: 0.979505290539, gone: 0.0146324886326, all_shifted: 8.39769117387e-05}
              8: {no_reference: 0.00588144250116, as_expected: 9.73268720565e-05, displaced: 0.893558065306, gone: 0.100414501885, all_shifted: 4.86634360283e-05}
              16: {no_reference: 0.000890075656431, as_expected: 0.000350538784825, displaced: 0.941010158775, gone: 0.0575739573914, all_shifted: 0.000175269392413}
              32: {no_reference: 0.00349854227405, as_expected: 0.000588468612326, displaced: 0.989734068684, gone: 0.00588468612326, all_shifted: 0.000294234306163}
            gone:
              1: {no_reference: 0.0251785143356, as_expected: 0.0099012669336, displaced: 0.0203918765163, gone: 0.944444150407, all_shifted: 8.41918070213e-05}
              2: {no_reference: 8.42711246673e-05, as_expected: 0.00702429523494, displaced: 0.342196446895, gone: 0.650635258217, all_shifted: 5.97285289697e-05}
              4: {no_reference: 0.000662521764875, as_expected: 0.000267080112928, displaced: 0.0317657128622, gone: 0.967215658556, all_shifted: 8.90267043093e-05}
              8: {no_reference: 0.000224280169844, as_expected: 0.000187007985621, displaced: 0.00795430283064, gone: 0.991572073019, all_shifted: 6.23359952071e-05}
              16: {no_reference: 0.000428695524644, as_expected: 0.000137753580878, displaced: 0.000596932183805, gone: 0.99879070085, all_shifted: 4.59178602927e-05}
              32: {no_reference: 0.00223468943698, as_expected: 0.000622651644762, displaced: 0.0026981571273, gone: 0.994236951243, all_shifted: 0.000207550548254}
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
          1: {no_reference: 0.996534989977, as_expected: 0.00248942467659, displaced: 6.72817480159e-05, gone: 0.000874662724207, all_shifted: 3.3640874008e-05}
          2: {no_reference: 0.998226825857, as_expected: 0.00127393093779, displaced: 3.44305658861e-05, gone: 0.000447597356519, all_shifted: 1.7215282943e-05}
          4: {no_reference: 0.975461678927, as_expected: 0.0245219442817, displaced: 1.12943387195e-06, gone: 1.46826403354e-05, all_shifted: 5.64716935977e-07}
          8: {no_reference: 0.971533104994, as_expected: 0.0237172401875, displaced: 8.74194543458e-07, gone: 0.00474834352694, all_shifted: 4.37097271729e-07}
          16: {no_reference: 0.990378571041, as_expected: 0.00370874736014, displaced: 4.76827223641e-07, gone: 0.00591196635849, all_shifted: 2.3841361182e-07}
          32: {no_reference: 0.998422496841, as_expected: 2.45883585914e-05, displaced: 0.000515090824358, gone: 0.00103749170127, all_shifted: 3.32275116101e-07}
        as_expected:
          1: {no_reference: 0.00173651165585, as_expected: 0.818343922657, displaced: 0.00848600482775, gone: 0.169733130571, all_shifted: 0.00170043028882}
          2: {no_reference: 0.0132912880723, as_expected: 0.901915161835, displaced: 0.0011324806834, gone: 0.0819639029421, all_shifted: 0.00169716646696}
          4: {no_reference: 0.00317172276083, as_expected: 0.959527615388, displaced: 0.00108692319132, gone: 0.0329567022706, all_shifted: 0.00325703638907}
          8: {no_reference: 0.0273331325611, as_expected: 0.966057402803, displaced: 0.000488542641567, gone: 0.00465780890697, all_shifted: 0.00146311308731}
          16: {no_reference: 0.00529680019005, as_expected: 0.993382205983, displaced: 0.000651063783991, gone: 0.000669147056267, all_shifted: 7.82987047008e-07}
          32: {no_reference: 1.42710687932e-05, as_expected: 0.991932787477, displaced: 8.62252619084e-07, gone: 0.00805125614212, all_shifted: 8.23059318216e-07}
        displaced:
          1: {no_reference: 0.0411873840445, as_expected: 0.455350935265, displaced: 0.469108874969, gone: 0.00111253673209, all_shifted: 0.0332402689895}
          2: {no_reference: 0.0139455782313, as_expected: 0.106129777633, displaced: 0.875665586331, gone: 0.00141968593505, all_shifted: 0.00283937187009}
          4: {no_reference: 0.0100985221675, as_expected: 0.0556443897111, displaced: 0.930696068018, gone: 0.00118700670102, all_shifted: 0.00237401340203}
          8: {no_reference: 0.015291750503, as_expected: 0.0425506855295, displaced: 0.939434488966, gone: 0.000907691667007, all_shifted: 0.00181538333401}
          16: {no_reference: 0.00160213618158, as_expected: 0.0206734350857, displaced: 0.97446020214, gone: 0.00108807553082, all_shifted: 0.00217615106165}
          32: {no_reference: 0.00349854227405, as_expected: 0.138200932093, displaced: 0.836479325828, gone: 0.00727373326807, all_shifted: 0.0145474665361}
        gone:
          1: {no_reference: 0.0222476820245, as_expected: 0.557795774959, displaced: 6.93988101025e-06, gone: 0.406093641418, all_shifted: 0.013855961718}
          2: {no_reference: 0.00249442529015, as_expected: 0.403244520302, displaced: 1.09372663624e-05, gone: 0.580524049493, all_shifted: 0.0137260676481}
          4: {no_reference: 0.00788400900201, as_expected: 0.339612988496, displaced: 2.40403386222e-05, gone: 0.640136829595, all_shifted: 0.0123421325679}
          8: {no_reference: 0.000470988356672, as_expected: 0.0861355066123, displaced: 4.8747258237e-05, gone: 0.876268132373, all_shifted: 0.0370766253996}
          16: {no_reference: 0.000428695524644, as_expected: 0.0390767552655, displaced: 7.35908762062e-05, gone: 0.959022731686, all_shifted: 0.00139822664792}
          32: {no_reference: 0.00223468943698, as_expected: 0.433207996655, displaced: 0.000815834268653, gone: 0.548240628535, all_shifted: 0.0155008511044}
        all_shifted:
          1: {no_reference: 0.000497611464968, as_expected: 0.0692747733145, displaced: 0.000271564725616, gone: 0.0356557543783, all_shifted: 0.894300296117}
          2: {no_reference: 0.000370315508814, as_expected: 0.0381185954028, displaced: 0.000197817092927, gone: 0.0259728786985, all_shifted: 0.935340393297}
          4: {no_reference: 0.000286911114937, as_expected: 0.000831422460982, displaced: 0.000151167720179, gone: 0.048145952949, all_shifted: 0.950584545755}
          8: {no_reference: 0.000188444578449, as_expected: 0.0188284189184, displaced: 0.00619471430854, gone: 0.0189261293156, all_shifted: 0.955862292879}
          16: {no_reference: 0.000175951015237, as_expected: 0.000500768727356, displaced: 9.10488595192e-05, gone: 0.000591817586875, all_shifted: 0.998640413811}
          32: {no_reference: 0.000475330354596, as_expected: 0.00142134785122, displaced: 0.000258426882039, gone: 0.00167977473325, all_shifted: 0.996165120179}
      failure:
        no_reference:
          1: {no_reference: 0.996534989977, as_expected: 3.3252960344e-05, displaced: 5.8192680602e-05, gone: 0.00336525114179, all_shifted: 8.313240086e-06}
          2: {no_reference: 0.998226825857, as_expected: 1.70167731338e-05, displaced: 0.00169234447075, gone: 5.95587059682e-05, all_shifted: 4.25419328345e-06}
          4: {no_reference: 0.975461678927, as_expected: 0.0119957064775, displaced: 0.000212686490265, gone: 0.0122995443207, all_shifted: 3.03837843236e-05}
          8: {no_reference: 0.971533104994, as_expected: 0.00379816448319, displaced: 0.00759149431195, gone: 0.0170724015566, all_shifted: 4.8346544278e-06}
          16: {no_reference: 0.990378571041, as_expected: 4.76536958696e-05, displaced: 0.00473923393593, gone: 0.0048226279037, all_shifted: 1.19134239674e-05}
          32: {no_reference: 0.998422496841, as_expected: 1.51389605382e-05, displaced: 2.64931809418e-05, gone: 0.00153208627772, all_shifted: 3.78474013455e-06}
        as_expected:
          1: {no_reference: 0.00173651165585, as_expected: 0.933633348048, displaced: 0.0109277561859, gone: 0.0530952865439, all_shifted: 0.000607097565886}
          2: {no_reference: 0.0132912880723, as_expected: 0.929929829438, displaced: 0.0296176559535, gone: 0.0268541728586, all_shifted: 0.000307053677219}
          4: {no_reference: 0.00317172276083, as_expected: 0.902574204474, displaced: 0.0828969276618, gone: 0.0112287542461, all_shifted: 0.000128390857541}
          8: {no_reference: 0.0273331325611, as_expected: 0.879172526391, displaced: 0.0576036072092, gone: 0.0358015173053, all_shifted: 8.92165335393e-05}
          16: {no_reference: 0.00529680019005, as_expected: 0.99092502176, displaced: 0.00242882874647, gone: 0.00121441437323, all_shifted: 0.000134934930359}
          32: {no_reference: 1.42710687932e-05, as_expected: 0.982957670254, displaced: 0.0109466091496, gone: 0.00547330457478, all_shifted: 0.000608144952754}
        displaced:
          1: {no_reference: 0.0411873840445, as_expected: 0.000579406068757, displaced: 0.862779428699, gone: 0.0951640781535, all_shifted: 0.000289703034379}
          2: {no_reference: 0.0139455782313, as_expected: 0.0174676362846, displaced: 0.912872354725, gone: 0.0554936626325, all_shifted: 0.000220768127045}
          4: {no_reference: 0.0100985221675, as_expected: 0.000302316882259, displaced: 0.96310952297, gone: 0.0263384795387, all_shifted: 0.00015115844113}
          8: {no_reference: 0.015291750503, as_expected: 0.000253049867347, displaced: 0.923250969795, gone: 0.0610777049006, all_shifted: 0.000126524933673}
          16: {no_reference: 0.00160213618158, as_expected: 0.000350288957629, displaced: 0.940339505655, gone: 0.0575329247269, all_shifted: 0.000175144478815}
          32: {no_reference: 0.00349854227405, as_expected: 0.000588468612326, displaced: 0.989734068684, gone: 0.00588468612326, all_shifted: 0.000294234306163}
        gone:
          1: {no_reference: 0.0222476820245, as_expected: 0.0200880406482, displaced: 0.0413717605132, gone: 0.916121705497, all_shifted: 0.000170811316677}
          2: {no_reference: 0.00249442529015, as_expected: 0.0140322514038, displaced: 0.0835969177995, gone: 0.899757087382, all_shifted: 0.000119318124659}
          4: {no_reference: 0.00788400900201, as_expected: 0.000265150118638, displaced: 0.0315361650918, gone: 0.960226292415, all_shifted: 8.83833728793e-05}
          8: {no_reference: 0.000470988356672, as_expected: 0.00018696183887, displaced: 0.00795233999879, gone: 0.991327389193, all_shifted: 6.23206129568e-05}
          16: {no_reference: 0.000428695524644, as_expected: 0.000137753580878, displaced: 0.000596932183805, gone: 0.99879070085, all_shifted: 4.59178602927e-05}
          32: {no_reference: 0.00223468943698, as_expected: 0.000622651644762, displaced: 0.0026981571273, gone: 0.994236951243, all_shifted: 0.000207550548254}
        all_shifted:
          1: {no_reference: 0.000497611464968, as_expected: 0.273716604581, displaced: 0.289003968134, gone: 0.436053846127, all_shifted: 0.000727969693034}
          2: {no_reference: 0.000370315508814, as_expected: 0.273751464944, displaced: 0.289040775487, gone: 0.436109381653, all_shifted: 0.000728062406767}
          4: {no_reference: 0.000286911114937, as_expected: 0.273774305478, displaced: 0.289064891688, gone: 0.436145768567, all_shifted: 0.000728123152866}
          8: {no_reference: 0.000188444578449, as_expected: 0.273801270822, displaced: 0.289093363075, gone: 0.436188726655, all_shifted: 0.000728194869207}
          16: {no_reference: 0.000175951015237, as_expected: 0.27380469222, displaced: 0.289096975562, gone: 0.436194177234, all_shifted: 0.000728203968671}
          32: {no_reference: 0.000475330354596, as_expected: 0.273722706327, displaced: 0.28901041067, gone: 0.436063566728, all_shifted: 0.000727985921082}
