// Calibrate: smoothed counts, exact on small hand-counted data, and consistent on
// large samples drawn from known parameters.
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "faultline/isolation/calibration.h"

namespace faultline::isolation {
namespace {

IsolatorParams Base() {
  IsolatorParams p;
  for (FailureType t : kAllFailureTypes) {
    const auto n = static_cast<std::size_t>(NumSymbols(t));
    auto& m = p.models[static_cast<std::size_t>(t)];
    m.cpt_success.assign(n, 1.0 / static_cast<double>(n));
    m.cpt_failure.assign(n, 1.0 / static_cast<double>(n));
  }
  return p;
}

// Base() under autoregressive emissions, every next-symbol row the uniform CPT.
IsolatorParams AutoregressiveBase() {
  IsolatorParams p = Base();
  p.emissions = EmissionModel::kAutoregressive;
  for (auto& m : p.models) {
    m.next_success.assign(m.cpt_success.size(), m.cpt_success);
    m.next_failure.assign(m.cpt_failure.size(), m.cpt_failure);
  }
  return p;
}

// Elementwise within 1e-15 (a few ulps of these hand-computed fractions).
void ExpectNear(const std::vector<double>& actual, const std::vector<double>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t k = 0; k < actual.size(); ++k) EXPECT_NEAR(actual[k], expected[k], 1e-15) << "entry " << k;
}

const FailureModelParams& Model(const CalibrationResult& r, FailureType t) {
  return r.params.models[static_cast<std::size_t>(t)];
}

TEST(Calibrate, SmoothedCountsOnHandCountedData) {
  CalibrationCounts c;
  // Gripper, success: holding x3, weak x1 (alphabet idle, holding, weak, empty, closed_empty,
  // off_command).
  for (int i = 0; i < 3; ++i) c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, i == 0 ? -1 : kGripperHolding);
  c.AddTick(FailureType::kGripper, kSuccess, kGripperWeak, kGripperHolding);
  c.AddFirstNode(FailureType::kGripper, kSuccess);
  c.AddFirstNode(FailureType::kGripper, kFailure);
  c.AddNodeTransition(FailureType::kGripper, kSuccess, kSuccess);
  c.AddNodeTransition(FailureType::kGripper, kFailure, kFailure);
  c.AddOnsetTick(FailureType::kGripper, false);
  c.AddOnsetTick(FailureType::kGripper, true);
  const CalibrationResult r = Calibrate(c, Base(), 1.0);
  const FailureModelParams& g = Model(r, FailureType::kGripper);
  // (count + 1) / (4 + 6): idle 1/10, holding 4/10, weak 2/10, empty, closed_empty and
  // off_command 1/10.
  EXPECT_DOUBLE_EQ(g.cpt_success[kGripperIdle], 1.0 / 10);
  EXPECT_DOUBLE_EQ(g.cpt_success[kGripperHolding], 4.0 / 10);
  EXPECT_DOUBLE_EQ(g.cpt_success[kGripperWeak], 2.0 / 10);
  EXPECT_DOUBLE_EQ(g.cpt_success[kGripperEmpty], 1.0 / 10);
  EXPECT_DOUBLE_EQ(g.cpt_success[kGripperClosedEmpty], 1.0 / 10);
  EXPECT_DOUBLE_EQ(g.cpt_success[kGripperOffCommand], 1.0 / 10);
  EXPECT_DOUBLE_EQ(g.prior_failure, 2.0 / 4);   // (1 + 1) / (2 + 2)
  EXPECT_DOUBLE_EQ(g.onset, 1.0 / 3);           // S->F: (0 + 1) / (1 + 2)
  EXPECT_DOUBLE_EQ(g.recovery, 1.0 / 3);        // F->S: (0 + 1) / (1 + 2)
  EXPECT_DOUBLE_EQ(g.tick_onset, 2.0 / 4);      // (1 + 1) / (2 + 2)
  // No failure ticks at all: the base CPT stays, with 0 samples reported.
  EXPECT_EQ(g.cpt_failure, Base().models[static_cast<std::size_t>(FailureType::kGripper)].cpt_failure);
  bool found = false;
  for (const EstimateSupport& s : r.support) {
    if (s.field == "models.gripper.cpt.failure") {
      EXPECT_EQ(s.samples, 0.0);
      found = true;
    }
    if (s.field == "models.gripper.cpt.success") {
      EXPECT_EQ(s.samples, 4.0);
    }
  }
  EXPECT_TRUE(found);
}

TEST(Calibrate, RecoversKnownCptsFromLargeSamples) {
  const std::vector<double> truth_s = {0.30, 0.60, 0.04, 0.03, 0.03};
  const std::vector<double> truth_f = {0.30, 0.05, 0.03, 0.59, 0.03};
  std::mt19937_64 rng(11);
  std::discrete_distribution<int> ds(truth_s.begin(), truth_s.end());
  std::discrete_distribution<int> df(truth_f.begin(), truth_f.end());
  constexpr int kN = 50000;
  CalibrationCounts c;
  for (int i = 0; i < kN; ++i) {
    c.AddTick(FailureType::kVision, kSuccess, ds(rng), /*previous_symbol=*/-1);
    c.AddTick(FailureType::kVision, kFailure, df(rng), /*previous_symbol=*/-1);
  }
  const CalibrationResult r = Calibrate(c, Base(), 1.0);
  const FailureModelParams& v = Model(r, FailureType::kVision);
  for (std::size_t y = 0; y < truth_s.size(); ++y) {
    // 5 binomial standard errors sqrt(p(1-p)/n) (a false alarm ~ 1e-6 per entry),
    // plus the smoothing bias of at most 5 / n.
    const double tol_s = 5.0 * std::sqrt(truth_s[y] * (1 - truth_s[y]) / kN) + 5.0 / kN;
    const double tol_f = 5.0 * std::sqrt(truth_f[y] * (1 - truth_f[y]) / kN) + 5.0 / kN;
    EXPECT_NEAR(v.cpt_success[y], truth_s[y], tol_s) << y;
    EXPECT_NEAR(v.cpt_failure[y], truth_f[y], tol_f) << y;
  }
}

TEST(Calibrate, MergeEqualsCountingTogether) {
  CalibrationCounts a, b, both;
  a.AddTick(FailureType::kExternal, kFailure, kExternalGone, -1);
  b.AddTick(FailureType::kExternal, kFailure, kExternalDisplaced, -1);
  b.AddTick(FailureType::kExternal, kFailure, kExternalDisplaced, kExternalDisplaced);
  both.AddTick(FailureType::kExternal, kFailure, kExternalGone, -1);
  both.AddTick(FailureType::kExternal, kFailure, kExternalDisplaced, -1);
  both.AddTick(FailureType::kExternal, kFailure, kExternalDisplaced, kExternalDisplaced);
  a.Merge(b);
  EXPECT_EQ(a.counts(FailureType::kExternal).emissions[kFailure],
            both.counts(FailureType::kExternal).emissions[kFailure]);
  EXPECT_EQ(a.counts(FailureType::kExternal).runs, 2.0);
  EXPECT_EQ(a.counts(FailureType::kExternal).runs, both.counts(FailureType::kExternal).runs);
}

TEST(Calibrate, AutoregressiveTablesAreSmoothedCountsPerPreviousSymbolAndTheWeightIsOne) {
  // Gripper ticks of one action (h = holding, w = weak, e = empty):
  //   success: h h h w     -> next[S][h] = {h: 2, w: 1}
  //   failure: e e h       -> next[F][e] = {e: 1, h: 1}; next[F][h] has no sample
  CalibrationCounts c;
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, -1);
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, kGripperHolding);
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, kGripperHolding);
  c.AddTick(FailureType::kGripper, kSuccess, kGripperWeak, kGripperHolding);
  c.AddTick(FailureType::kGripper, kFailure, kGripperEmpty, -1);
  c.AddTick(FailureType::kGripper, kFailure, kGripperEmpty, kGripperEmpty);
  c.AddTick(FailureType::kGripper, kFailure, kGripperHolding, kGripperEmpty);
  IsolatorParams base = AutoregressiveBase();
  for (auto& m : base.models) m.evidence_weight = 0.25;
  const CalibrationResult r = Calibrate(c, base, 1.0);
  const FailureModelParams& g = Model(r, FailureType::kGripper);
  // (count + 1) / (3 + 6) over idle, holding, weak, empty, closed_empty, off_command.
  ExpectNear(g.next_success[kGripperHolding], {1.0 / 9, 3.0 / 9, 2.0 / 9, 1.0 / 9, 1.0 / 9, 1.0 / 9});
  // (count + 1) / (2 + 6).
  ExpectNear(g.next_failure[kGripperEmpty], {1.0 / 8, 2.0 / 8, 1.0 / 8, 2.0 / 8, 1.0 / 8, 1.0 / 8});
  // No sample: the smoothed CPT, (count + 1) / (3 + 6) over the failure ticks.
  ExpectNear(g.next_failure[kGripperHolding], {1.0 / 9, 2.0 / 9, 1.0 / 9, 3.0 / 9, 1.0 / 9, 1.0 / 9});
  EXPECT_EQ(g.evidence_weight, 1.0);
  bool reported = false;
  for (const EstimateSupport& e : r.support) {
    if (e.field == "models.gripper.next.success") {
      EXPECT_EQ(e.samples, 3.0);
      reported = true;
    }
    EXPECT_NE(e.field, "models.gripper.evidence_weight");
  }
  EXPECT_TRUE(reported);
}

TEST(Calibrate, TiedNoEvidenceHoldsInEveryNextSymbolRow) {
  CalibrationCounts c;
  c.AddTick(FailureType::kGripper, kSuccess, kGripperIdle, kGripperHolding);
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, kGripperHolding);
  c.AddTick(FailureType::kGripper, kFailure, kGripperEmpty, kGripperHolding);
  c.AddTick(FailureType::kGripper, kFailure, kGripperEmpty, kGripperHolding);
  const CalibrationResult r = Calibrate(c, AutoregressiveBase(), 1.0, /*tie_no_evidence=*/true);
  const FailureModelParams& g = Model(r, FailureType::kGripper);
  for (std::size_t p = 0; p < g.next_success.size(); ++p) {
    EXPECT_NEAR(g.next_success[p][kGripperIdle], g.next_failure[p][kGripperIdle], 1e-15) << p;
    double sum = 0.0;
    for (double v : g.next_failure[p]) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-12) << p;
  }
  // Pooled over both latents of the row "after holding": (1 + 0 + 2) / (4 + 2 * 6).
  EXPECT_NEAR(g.next_success[kGripperHolding][kGripperIdle], 3.0 / 16, 1e-15);
}

TEST(Calibrate, EvidenceWeightIsRunsPerTickPooledOverLatents) {
  // Localization symbols of two related actions (c = consistent, s = common_shift), a fault starting at action 1's fourth tick:
  //   action 1: c c c | s s      latents S S S F F   runs: c c c, s s       -> 2
  //   action 2: s s c            latents F F F       runs: s s (new action), c -> 2
  // 4 runs over 8 ticks (5 failure ticks, 3 success): w = 1/2. The first tick of
  // an action starts a run even when it repeats the previous action's last symbol.
  struct Tick {
    int latent, symbol, previous;
  };
  constexpr int c_ = kLocalizationConsistent;
  constexpr int s_ = kLocalizationCommonShift;
  const Tick ticks[] = {{kSuccess, c_, -1}, {kSuccess, c_, c_}, {kSuccess, c_, c_}, {kFailure, s_, c_},
                        {kFailure, s_, s_}, {kFailure, s_, -1}, {kFailure, s_, s_}, {kFailure, c_, s_}};
  CalibrationCounts c;
  for (const Tick& t : ticks) c.AddTick(FailureType::kLocalization, t.latent, t.symbol, t.previous);
  EXPECT_EQ(c.counts(FailureType::kLocalization).runs, 4.0);
  IsolatorParams base = Base();
  for (auto& m : base.models) m.evidence_weight = 0.25;
  const CalibrationResult r = Calibrate(c, base, 1.0);
  EXPECT_DOUBLE_EQ(Model(r, FailureType::kLocalization).evidence_weight, 0.5);
  // No ticks of the gripper: its base weight stays, with 0 samples.
  EXPECT_EQ(Model(r, FailureType::kGripper).evidence_weight, 0.25);
  int found = 0;
  for (const EstimateSupport& s : r.support) {
    if (s.field == "models.localization.evidence_weight") {
      EXPECT_EQ(s.samples, 8.0);
      ++found;
    }
    if (s.field == "models.gripper.evidence_weight") {
      EXPECT_EQ(s.samples, 0.0);
      ++found;
    }
  }
  EXPECT_EQ(found, 2);
}

TEST(Calibrate, TiedNoEvidenceSymbolHasLikelihoodRatioOne) {
  CalibrationCounts c;
  // Gripper, success: idle x6, holding x2; failure: idle x1, empty x3.
  for (int i = 0; i < 6; ++i) c.AddTick(FailureType::kGripper, kSuccess, kGripperIdle, i == 0 ? -1 : kGripperIdle);
  for (int i = 0; i < 2; ++i) c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, i == 0 ? -1 : kGripperHolding);
  c.AddTick(FailureType::kGripper, kFailure, kGripperIdle, -1);
  for (int i = 0; i < 3; ++i) c.AddTick(FailureType::kGripper, kFailure, kGripperEmpty, i == 0 ? -1 : kGripperEmpty);
  const FailureModelParams untied = Model(Calibrate(c, Base(), 1.0), FailureType::kGripper);
  const FailureModelParams g = Model(Calibrate(c, Base(), 1.0, /*tie_no_evidence=*/true), FailureType::kGripper);
  // Pooled idle (six symbols): (6 + 1 + 2 * 1) / (8 + 4 + 2 * 6 * 1) = 9 / 24.
  EXPECT_NEAR(g.cpt_success[kGripperIdle], 9.0 / 24, 1e-12);
  EXPECT_NEAR(g.cpt_failure[kGripperIdle], 9.0 / 24, 1e-12);
  // The other symbols keep their untied proportions: success (2+1)/14 of holding,
  // rescaled from 1 - 7/14 to 1 - 9/24: 3/14 * (15/24) / (7/14) = 15/56.
  EXPECT_NEAR(g.cpt_success[kGripperHolding], 15.0 / 56, 1e-12);
  EXPECT_NEAR(g.cpt_failure[kGripperEmpty] / g.cpt_failure[kGripperHolding],
              untied.cpt_failure[kGripperEmpty] / untied.cpt_failure[kGripperHolding], 1e-12);
  for (const auto* row : {&g.cpt_success, &g.cpt_failure}) {
    double sum = 0.0;
    for (double v : *row) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
}

TEST(Calibrate, PerActionTablesAreSmoothedTowardsTheTypesOnHandCountedData) {
  IsolatorParams base = Base();
  base.relations["pick-up"] = {Relation{FailureType::kGripper, -1}};
  base.relations["move-to-loc"] = {Relation{FailureType::kLocalization, -1}};
  CalibrationCounts c;
  // Gripper in pick-up: success holding x3 then weak (2 runs), failure empty x2 (1 run).
  for (int i = 0; i < 3; ++i) c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, i == 0 ? -1 : kGripperHolding, "pick-up");
  c.AddTick(FailureType::kGripper, kSuccess, kGripperWeak, kGripperHolding, "pick-up");
  for (int i = 0; i < 2; ++i) c.AddTick(FailureType::kGripper, kFailure, kGripperEmpty, i == 0 ? -1 : kGripperEmpty, "pick-up");
  // Idle x4 with no action, and x2 in an action the base does not relate the gripper to.
  for (int i = 0; i < 4; ++i) c.AddTick(FailureType::kGripper, kSuccess, kGripperIdle, i == 0 ? -1 : kGripperIdle);
  for (int i = 0; i < 2; ++i) c.AddTick(FailureType::kGripper, kSuccess, kGripperIdle, i == 0 ? -1 : kGripperIdle, "move-to-loc");
  const CalibrationResult r = Calibrate(c, base, 1.0, /*tie_no_evidence=*/false, /*by_action=*/true);
  const FailureModelParams& g = Model(r, FailureType::kGripper);
  // Pooled over all 12 ticks: success (6, 3, 1, 0, 0, 0) -> (7, 4, 2, 1, 1, 1) / 16, failure
  // (0, 0, 0, 2, 0, 0) -> (1, 1, 1, 3, 1, 1) / 8; 5 runs, w = 5 / 12. Prior strength
  // s = 6 symbols * 1 / w = 14.4 ticks.
  ExpectNear(g.cpt_success, {7.0 / 16, 4.0 / 16, 2.0 / 16, 1.0 / 16, 1.0 / 16, 1.0 / 16});
  EXPECT_NEAR(g.evidence_weight, 5.0 / 12, 1e-15);
  ASSERT_EQ(g.by_action.size(), 1u);  // move-to-loc does not relate the gripper
  const ActionEmissions& pick = g.by_action.at("pick-up");
  EXPECT_NEAR(pick.evidence_weight, 3.0 / 6, 1e-15);
  const double s = 14.4;
  ExpectNear(pick.cpt_success, {(0 + s * 7 / 16) / (4 + s), (3 + s * 4 / 16) / (4 + s), (1 + s * 2 / 16) / (4 + s),
                                (0 + s * 1 / 16) / (4 + s), (0 + s * 1 / 16) / (4 + s), (0 + s * 1 / 16) / (4 + s)});
  ExpectNear(pick.cpt_failure, {(s / 8) / (2 + s), (s / 8) / (2 + s), (s / 8) / (2 + s), (2 + s * 3 / 8) / (2 + s),
                                (s / 8) / (2 + s), (s / 8) / (2 + s)});
  int found = 0;
  for (const EstimateSupport& e : r.support) {
    if (e.field == "models.gripper.by_action.pick-up.cpt.success") found += e.samples == 4.0 ? 1 : 100;
    if (e.field == "models.gripper.by_action.pick-up.cpt.failure") found += e.samples == 2.0 ? 1 : 100;
  }
  EXPECT_EQ(found, 2);
  // Tied: the action's idle has one probability under both latents, and rows still sum to 1.
  const FailureModelParams tied = Model(Calibrate(c, base, 1.0, true, true), FailureType::kGripper);
  const ActionEmissions& t = tied.by_action.at("pick-up");
  EXPECT_DOUBLE_EQ(t.cpt_success[kGripperIdle], t.cpt_failure[kGripperIdle]);
  for (const auto* row : {&t.cpt_success, &t.cpt_failure}) {
    double sum = 0.0;
    for (double v : *row) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-12);
  }
  // Without by_action no table is estimated, and none is kept from the base.
  IsolatorParams with_table = base;
  with_table.models[static_cast<std::size_t>(FailureType::kGripper)].by_action["pick-up"] = pick;
  EXPECT_TRUE(Model(Calibrate(c, with_table, 1.0), FailureType::kGripper).by_action.empty());
}

TEST(Calibrate, RunClassRowsAreSmoothedTowardsTheFirstOrderRow) {
  // Gripper ticks of one action, success: h h h h w (h = holding, w = weak), so after h the
  // run had lasted 1, 2, 3 and 4 ticks; classes {1, 3}: runs of 1-2 ticks and of 3 or more.
  CalibrationCounts c;
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, -1);
  for (int run = 1; run <= 3; ++run) c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, kGripperHolding, "", run);
  c.AddTick(FailureType::kGripper, kSuccess, kGripperWeak, kGripperHolding, "", 4);
  IsolatorParams base = AutoregressiveBase();
  base.run_bins = {1, 3};
  for (auto& m : base.models) {
    m.next_success.assign(2 * m.cpt_success.size(), m.cpt_success);
    m.next_failure.assign(2 * m.cpt_failure.size(), m.cpt_failure);
  }
  const CalibrationResult r = Calibrate(c, base, 1.0);
  const FailureModelParams& g = Model(r, FailureType::kGripper);
  ASSERT_EQ(g.next_success.size(), 2u * kNumGripperSymbols);
  // First order after h: {h: 3, w: 1}, (count + 1) / (4 + 6) = h 0.4, w 0.2, the rest 0.1.
  // Class 1-2: {h: 2}, (n + 6 P) / (2 + 6): h (2 + 2.4) / 8, w 1.2 / 8, the rest 0.6 / 8.
  ExpectNear(g.next_success[kGripperHolding], {0.075, 0.55, 0.15, 0.075, 0.075, 0.075});
  // Class 3+: {h: 1, w: 1}: h (1 + 2.4) / 8, w (1 + 1.2) / 8.
  ExpectNear(g.next_success[kNumGripperSymbols + kGripperHolding], {0.075, 0.425, 0.275, 0.075, 0.075, 0.075});
  // A row without samples in any class: the smoothed CPT in both classes.
  ExpectNear(g.next_success[kNumGripperSymbols + kGripperEmpty], g.cpt_success);
  // The counts land in one row per run length: a run of 70 ticks is counted as the longest.
  CalibrationCounts longest;
  longest.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, kGripperHolding, "", 70);
  const auto& next = longest.counts(FailureType::kGripper).next[kSuccess];
  EXPECT_EQ(next[static_cast<std::size_t>(kMaxRunClassEdge - 1) * kNumGripperSymbols + kGripperHolding][kGripperHolding],
            1.0);
  EXPECT_THROW(c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, kGripperHolding, "", 0), std::invalid_argument);
}

TEST(Calibrate, PerActionOnsetIsSmoothedTowardsTheTypes) {
  // Gripper: transitions from a success into pick-up S -> F once and S -> S three times, and
  // four more S -> S elsewhere (no action named).
  IsolatorParams base = Base();
  base.relations["pick-up"] = {Relation{FailureType::kGripper, -1}};
  CalibrationCounts c;
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, -1, "pick-up");
  c.AddNodeTransition(FailureType::kGripper, kSuccess, kFailure, "pick-up");
  for (int i = 0; i < 3; ++i) c.AddNodeTransition(FailureType::kGripper, kSuccess, kSuccess, "pick-up");
  for (int i = 0; i < 4; ++i) c.AddNodeTransition(FailureType::kGripper, kSuccess, kSuccess);
  c.AddNodeTransition(FailureType::kGripper, kFailure, kFailure, "pick-up");  // not from a success
  const CalibrationResult r = Calibrate(c, base, 1.0, false, /*by_action=*/true);
  const FailureModelParams& g = Model(r, FailureType::kGripper);
  EXPECT_NEAR(g.onset, 2.0 / 10, 1e-15);  // (1 + 1) / (8 + 2)
  // (n_a(S -> F) + 2 onset) / (n_a(S -> .) + 2) = (1 + 0.4) / (4 + 2).
  ASSERT_TRUE(g.by_action.at("pick-up").onset.has_value());
  EXPECT_NEAR(*g.by_action.at("pick-up").onset, 1.4 / 6, 1e-15);
  // Without transitions into an action, it keeps the type's onset.
  CalibrationCounts ticks_only;
  ticks_only.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, -1, "pick-up");
  EXPECT_FALSE(Model(Calibrate(ticks_only, base, 1.0, false, true), FailureType::kGripper)
                   .by_action.at("pick-up")
                   .onset.has_value());
}

TEST(Calibrate, PerActionNextTablesAreSmoothedTowardsTheTypes) {
  // Autoregressive emissions with per-action tables: pick-up's ticks h h w give after h
  // {h: 1, w: 1}, and so does the type (every tick is pick-up's).
  IsolatorParams base = AutoregressiveBase();
  base.relations["pick-up"] = {Relation{FailureType::kGripper, -1}};
  CalibrationCounts c;
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, -1, "pick-up");
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, kGripperHolding, "pick-up", 1);
  c.AddTick(FailureType::kGripper, kSuccess, kGripperWeak, kGripperHolding, "pick-up", 2);
  const CalibrationResult r = Calibrate(c, base, 1.0, false, /*by_action=*/true);
  const FailureModelParams& g = Model(r, FailureType::kGripper);
  // The type: (count + 1) / (2 + 6) = h 2/8, w 2/8, the rest 1/8.
  ExpectNear(g.next_success[kGripperHolding], {0.125, 0.25, 0.25, 0.125, 0.125, 0.125});
  // The action: (n + 6 P) / (2 + 6) = h (1 + 1.5) / 8, w the same, the rest 0.75 / 8.
  const ActionEmissions& a = g.by_action.at("pick-up");
  ExpectNear(a.next_success[kGripperHolding], {0.09375, 0.3125, 0.3125, 0.09375, 0.09375, 0.09375});
  EXPECT_EQ(a.evidence_weight, 1.0);  // the tables model the persistence
  bool reported = false;
  for (const EstimateSupport& e : r.support) {
    if (e.field == "models.gripper.by_action.pick-up.next.success") {
      EXPECT_EQ(e.samples, 2.0);
      reported = true;
    }
  }
  EXPECT_TRUE(reported);
}

TEST(Calibrate, PerActionCheckTablesAreSmoothedTowardsTheTypesOnHandCountedData) {
  IsolatorParams base = Base();
  base.relations["pick-up"] = {Relation{FailureType::kGripper, -1}};
  base.relations["move-to-loc"] = {Relation{FailureType::kGripper, -1}};
  base.detection_checks = {"effect", "held"};
  for (auto& m : base.models) m.check_success = m.check_failure = {0.5, 0.5};
  CalibrationCounts c;
  c.AddTick(FailureType::kGripper, kFailure, kGripperEmpty, -1, "pick-up");
  c.AddTick(FailureType::kGripper, kSuccess, kGripperHolding, -1, "move-to-loc");
  // Gripper failed: held x3 in pick-up, effect x1 in move-to-loc; gripper fine: held x1 in pick-up.
  for (int i = 0; i < 3; ++i) c.AddDetection(FailureType::kGripper, kFailure, "held", "pick-up");
  c.AddDetection(FailureType::kGripper, kFailure, "effect", "move-to-loc");
  c.AddDetection(FailureType::kGripper, kSuccess, "held", "pick-up");
  const FailureModelParams g = Model(Calibrate(c, base, 1.0, false, true), FailureType::kGripper);
  // The type's: failure (1, 3) -> (2, 4) / 6; success (0, 1) -> (1, 2) / 3.
  ExpectNear(g.check_failure, {2.0 / 6, 4.0 / 6});
  ExpectNear(g.check_success, {1.0 / 3, 2.0 / 3});
  // Pick-up, s = 2 checks * 1: failure (0 + 2 * 2/6, 3 + 2 * 4/6) / 5, success (0 + 2/3, 1 + 4/3) / 3.
  const ActionEmissions& pick = g.by_action.at("pick-up");
  ExpectNear(pick.check_failure, {(2.0 * 2 / 6) / 5, (3 + 2.0 * 4 / 6) / 5});
  ExpectNear(pick.check_success, {(2.0 / 3) / 3, (1 + 4.0 / 3) / 3});
  // Move-to-loc saw no success detection: that row is the type's.
  const ActionEmissions& move = g.by_action.at("move-to-loc");
  ExpectNear(move.check_success, g.check_success);
  ExpectNear(move.check_failure, {(1 + 2.0 * 2 / 6) / 3, (2.0 * 4 / 6) / 3});
}

TEST(Calibrate, RejectsBadInput) {
  CalibrationCounts c;
  EXPECT_THROW(c.AddTick(FailureType::kGripper, 2, 0, -1), std::invalid_argument);
  EXPECT_THROW(c.AddTick(FailureType::kGripper, kSuccess, kNumGripperSymbols, -1), std::invalid_argument);
  EXPECT_THROW(Calibrate(c, Base(), -1.0), std::invalid_argument);
}

}  // namespace
}  // namespace faultline::isolation
