// The isolator's HHMM (isolator.h) against brute-force enumeration of every joint
// upper/lower latent assignment of small random models (random evidence weights
// too: emissions P(y | x)^w, independent or autoregressive with random run-length classes), and paper mode and the evidence weight against
// hand-computed examples.
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "brute_force.h"
#include "faultline/isolation/isolator.h"

namespace faultline::isolation {
namespace {

using testing::ChainParams;
using testing::EnumerateHhmmExact;
using testing::EnumerateHhmmPaper;
using testing::Summarise;
using testing::UniformIn;
using testing::UniformInt;
using testing::WeightOfLabels;

// ---------------------------------------------------------------------------
// Model and driver.

// Relation table: "a" relates the gripper only; "b" relates nothing, so it
// exercises extendPreviousState (no node, its ticks are no evidence).
IsolatorParams MakeParams(const ChainParams& c, bool carry_belief) {
  IsolatorParams p;
  p.carry_belief = carry_belief;
  p.relations["a"] = {Relation{FailureType::kGripper, -1}};
  p.relations["b"] = {};
  p.relations["c"] = {Relation{FailureType::kGripper, -1}};
  for (FailureType t : kAllFailureTypes) {
    FailureModelParams& m = p.models[static_cast<std::size_t>(t)];
    const auto n = static_cast<std::size_t>(NumSymbols(t));
    m.cpt_success.assign(n, 1.0 / static_cast<double>(n));
    m.cpt_failure.assign(n, 1.0 / static_cast<double>(n));
  }
  FailureModelParams& g = p.models[static_cast<std::size_t>(FailureType::kGripper)];
  g.prior_failure = c.prior;
  g.onset = c.onset;
  g.recovery = c.recovery;
  g.tick_onset = c.tick_onset;
  g.cpt_success = c.cpt_s;
  g.cpt_failure = c.cpt_f;
  g.evidence_weight = c.evidence_weight;
  if (!c.next_s.empty()) {
    p.emissions = EmissionModel::kAutoregressive;
    p.run_bins = c.run_bins;
    for (FailureType t : kAllFailureTypes) {
      FailureModelParams& m = p.models[static_cast<std::size_t>(t)];
      m.next_success.assign(c.run_bins.size() * m.cpt_success.size(), m.cpt_success);
      m.next_failure.assign(c.run_bins.size() * m.cpt_failure.size(), m.cpt_failure);
    }
    g.next_success = c.next_s;
    g.next_failure = c.next_f;
  }
  return p;
}

// Random next-symbol tables (autoregressive emissions) for half of the chains, with one to
// three run-length classes.
void MaybeAutoregressive(std::mt19937_64& rng, ChainParams* c) {
  if (UniformInt(rng, 2) == 0) return;
  const std::vector<std::vector<int>> bins = {{1}, {1, 2}, {1, 3}, {1, 2, 3}};
  c->run_bins = bins[static_cast<std::size_t>(UniformInt(rng, static_cast<int>(bins.size())))];
  for (auto* table : {&c->next_s, &c->next_f}) {
    table->clear();
    for (std::size_t row = 0; row < c->run_bins.size() * kNumGripperSymbols; ++row) {
      table->push_back(testing::RandomDistribution(rng, kNumGripperSymbols, 0.0));
    }
  }
}

ChainParams RandomChain(std::mt19937_64& rng) {
  ChainParams c;
  c.prior = UniformIn(rng, 0.01, 0.99);
  c.onset = UniformIn(rng, 0.01, 0.99);
  c.recovery = UniformIn(rng, 0.01, 0.99);
  c.tick_onset = UniformIn(rng, 0.01, 0.99);
  c.cpt_s = testing::RandomDistribution(rng, kNumGripperSymbols, 0.0);
  c.cpt_f = testing::RandomDistribution(rng, kNumGripperSymbols, 0.0);
  c.evidence_weight = 1.0 - testing::Uniform01(rng);  // (0, 1]
  MaybeAutoregressive(rng, &c);
  return c;
}

struct ActionSpec {
  bool related = true;       // "a" (a gripper node) or "b" (no node)
  std::vector<int> symbols;  // one gripper symbol per tick
  bool own = false;          // a related action "c" instead of "a" (own emission tables, when given)
};
using Plan = std::vector<ActionSpec>;

// The symbols of the related actions only: what the brute force sees.
std::vector<std::vector<int>> RelatedNodes(const Plan& plan) {
  std::vector<std::vector<int>> nodes;
  for (const ActionSpec& a : plan) {
    if (a.related) nodes.push_back(a.symbols);
  }
  return nodes;
}

// K related actions with 0..max_ticks ticks each, randomly interleaved with
// unrelated actions whose ticks must not count.
Plan RandomPlan(std::mt19937_64& rng, int K, int max_ticks) {
  Plan plan;
  for (int n = 0; n < K; ++n) {
    if (UniformInt(rng, 3) == 0) {
      ActionSpec b{false, {}};
      for (int t = UniformInt(rng, 4); t > 0; --t) b.symbols.push_back(UniformInt(rng, kNumGripperSymbols));
      plan.push_back(b);
    }
    ActionSpec a{true, {}};
    for (int t = UniformInt(rng, max_ticks + 1); t > 0; --t) {
      // Half the ticks repeat the previous symbol: runs of every run-length class occur.
      const bool repeat = !a.symbols.empty() && UniformInt(rng, 2) == 1;
      a.symbols.push_back(repeat ? a.symbols.back() : UniformInt(rng, kNumGripperSymbols));
    }
    plan.push_back(a);
  }
  return plan;
}

// Drives one plan; ticks between actions (which must be ignored) are sent too.
void RunPlan(const IsolatorModel& model, const Plan& plan, IsolatorState* state, bool begin_plan = true) {
  const FeatureParams& fp = model.params().features;
  Observation obs;
  Expectation expect;
  if (begin_plan) BeginPlan(model, state);
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const double t0 = 10.0 * static_cast<double>(i);
    testing::GripperTick(kGripperEmpty, fp, t0, &obs, &expect);
    Update(model, obs, expect, state);  // outside an action: ignored
    BeginAction(model, static_cast<int>(i), !plan[i].related ? "b" : plan[i].own ? "c" : "a", {}, t0, state);
    for (std::size_t t = 0; t < plan[i].symbols.size(); ++t) {
      const int y = plan[i].symbols[t];
      testing::GripperTick(y, fp, t0 + 1.0 + static_cast<double>(t), &obs, &expect);
      ASSERT_EQ(GripperFeature(obs, expect, fp), y);  // the crafted tick gives the symbol
      Update(model, obs, expect, state);
    }
    EndAction(model, t0 + 9.0, state);
  }
}

int Gripper(const IsolatorModel& model) { return model.InstanceIndex(FailureType::kGripper); }

// Tolerances. The brute force sums at most 2^(K+1) * 2^(sum T) <= 2^21 linear-space
// products of <= 40 factors: relative error <= (2^21 + 40) eps ~ 5e-10 worst case
// (naive summation bound; ~sqrt of that in practice). Posteriors are ratios of
// such sums, so their absolute error is below that; the library's log-space
// recursion adds ~ (4K + sum T) eps |log P| ~ 1e-13. Hence the required 1e-9.
constexpr double kPosteriorTol = 1e-9;
double LogTol(double v) { return 1e-9 * std::max(1.0, std::abs(v)); }

// Checks one instance's upper chain against brute-force weights W (zmask bit 0 =
// z_0, bit n = z_n). Labels: the library maximises over z_1..z_K with z_0 and the
// lower paths summed out; accept any labelling whose weight equals the maximum to
// 1e-10 relative (covers near-ties), and require the exact argmax when it is
// unique by more than 1e-9.
void ExpectChainMatches(const UpperChainResult& r, const std::vector<double>& W, int K,
                        double p_tol, const std::string& where) {
  const testing::UpperSummary truth = Summarise(W, K);
  ASSERT_EQ(r.p_failure.size(), static_cast<std::size_t>(K)) << where;
  ASSERT_EQ(r.labels.size(), static_cast<std::size_t>(K)) << where;
  for (int n = 0; n < K; ++n) {
    EXPECT_NEAR(r.p_failure[static_cast<std::size_t>(n)], truth.p_failure[static_cast<std::size_t>(n)], p_tol)
        << where << " node " << n + 1;
  }
  EXPECT_NEAR(r.log_evidence, std::log(truth.total), LogTol(std::log(truth.total))) << where;
  // P(some node failed) = 1 - the weight of z_1..z_K = S (masks 0 and 1: z_0 summed out).
  EXPECT_NEAR(r.p_any_failure, 1.0 - (W[0] + W[1]) / truth.total, p_tol) << where;

  EXPECT_GE(WeightOfLabels(W, r.labels), truth.max_weight * (1.0 - 1e-10)) << where;
  // Labelling weights L(z_1..z_K) = W(z_0 = S, z) + W(z_0 = F, z), indexed by mask >> 1.
  std::vector<double> L(W.size() / 2);
  for (std::size_t m = 0; m < W.size(); m += 2) L[m >> 1] = W[m] + W[m | 1u];
  std::size_t best = 0;
  for (std::size_t m = 0; m < L.size(); ++m) {
    if (L[m] > L[best]) best = m;
  }
  double second = 0.0;
  for (std::size_t m = 0; m < L.size(); ++m) {
    if (m != best) second = std::max(second, L[m]);  // another labelling
  }
  const std::size_t argmax = best << 1;
  if (second < truth.max_weight * (1.0 - 1e-9)) {
    for (int n = 0; n < K; ++n) {
      EXPECT_EQ(r.labels[static_cast<std::size_t>(n)], static_cast<int>((argmax >> (n + 1)) & 1u))
          << where << " node " << n + 1;
    }
  }
}

constexpr std::array<double, 2> kFreshQ0{1.0, 0.0};

// ---------------------------------------------------------------------------
// Exact mode, one plan.

TEST(HhmmExactBruteForce, PosteriorsLabelsAndEvidenceEqualEnumeration) {
  std::mt19937_64 rng(4001);
  int failure_labels = 0, success_labels = 0, autoregressive = 0, binned = 0;
  for (int k = 0; k < 1000; ++k) {
    const ChainParams c = RandomChain(rng);
    autoregressive += c.next_s.empty() ? 0 : 1;
    binned += c.next_s.empty() || c.run_bins.size() == 1 ? 0 : 1;
    const IsolatorModel model(MakeParams(c, true), {"box"});
    IsolatorState state(model);
    const Plan plan = RandomPlan(rng, 1 + UniformInt(rng, 4), 4);
    RunPlan(model, plan, &state);
    const auto nodes = RelatedNodes(plan);
    const int K = static_cast<int>(nodes.size());
    ASSERT_EQ(state.instances()[static_cast<std::size_t>(Gripper(model))].nodes.size(),
              static_cast<std::size_t>(K));
    const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kExact);
    ExpectChainMatches(r, EnumerateHhmmExact(c, kFreshQ0, true, nodes), K, kPosteriorTol,
                       "case " + std::to_string(k));
    for (int l : r.labels) (l == kFailure ? failure_labels : success_labels)++;
  }
  // Both labels, both emission models and runs of every class occur, so the checks are not vacuous.
  EXPECT_GT(failure_labels, 250);
  EXPECT_GT(success_labels, 250);
  EXPECT_GT(autoregressive, 400);
  EXPECT_LT(autoregressive, 600);
  EXPECT_GT(binned, 250);
}

TEST(HhmmExactBruteForce, PerActionTablesEqualEnumerationWithEachNodesTables) {
  // Action "c" scores its ticks with its own CPTs, next-symbol tables and weight (by_action)
  // and is entered with its own onset (in half the cases), "a" with the type's: the
  // enumeration gives each node the tables and the onset of its action.
  std::mt19937_64 rng(4003);
  int own_nodes = 0, pooled_nodes = 0;
  for (int k = 0; k < 500; ++k) {
    const ChainParams c = RandomChain(rng);
    ChainParams own = c;
    own.cpt_s = testing::RandomDistribution(rng, kNumGripperSymbols, 0.0);
    own.cpt_f = testing::RandomDistribution(rng, kNumGripperSymbols, 0.0);
    own.evidence_weight = 1.0 - testing::Uniform01(rng);
    for (auto* table : {&own.next_s, &own.next_f}) {  // the action's own next-symbol tables too
      for (std::vector<double>& row : *table) row = testing::RandomDistribution(rng, kNumGripperSymbols, 0.0);
    }
    const bool own_onset = UniformInt(rng, 2) == 1;
    if (own_onset) own.onset = UniformIn(rng, 0.01, 0.99);
    IsolatorParams params = MakeParams(c, true);
    params.models[static_cast<std::size_t>(FailureType::kGripper)].by_action["c"] = {
        own.evidence_weight, own.cpt_s, own.cpt_f, {}, {}, own.next_s, own.next_f,
        own_onset ? std::optional<double>(own.onset) : std::nullopt};
    const IsolatorModel model(params, {"box"});
    IsolatorState state(model);
    Plan plan = RandomPlan(rng, 1 + UniformInt(rng, 4), 4);
    std::vector<ChainParams> node_emissions;
    for (ActionSpec& a : plan) {
      if (!a.related) continue;
      a.own = UniformInt(rng, 2) == 1;
      node_emissions.push_back(a.own ? own : c);
      (a.own ? own_nodes : pooled_nodes)++;
    }
    RunPlan(model, plan, &state);
    const auto nodes = RelatedNodes(plan);
    const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kExact);
    ExpectChainMatches(r, EnumerateHhmmExact(c, kFreshQ0, true, nodes, node_emissions), static_cast<int>(nodes.size()),
                       kPosteriorTol, "case " + std::to_string(k));
    // Paper mode keeps the type's one table (the paper's): the action's tables do not enter.
    const UpperChainResult paper = SolveUpperChain(model, state, Gripper(model), VerticalMode::kPaper);
    const std::vector<double> W = EnumerateHhmmPaper(c, kFreshQ0, true, nodes);
    const testing::UpperSummary truth = Summarise(W, static_cast<int>(nodes.size()));
    for (std::size_t n = 0; n < nodes.size(); ++n) EXPECT_NEAR(paper.p_failure[n], truth.p_failure[n], kPosteriorTol);
  }
  EXPECT_GT(own_nodes, 400);
  EXPECT_GT(pooled_nodes, 400);
}

TEST(HhmmExactBruteForce, TheDetectionCheckIsOneMoreObservationOfTheLastNode) {
  // ObserveDetection after the failed (last) action: the enumeration's joint weights
  // times P(check | z_K), and the flat chain's end times P(check | x_T), with the failed
  // action's own check tables when it has them.
  std::mt19937_64 rng(4010);
  int own_check_cases = 0;
  for (int k = 0; k < 300; ++k) {
    const ChainParams c = RandomChain(rng);
    IsolatorParams p = MakeParams(c, true);
    p.detection_checks = {"effect", "held", "pose"};
    for (FailureModelParams& m : p.models) {
      m.check_success = testing::RandomDistribution(rng, 3, 0.0);
      m.check_failure = testing::RandomDistribution(rng, 3, 0.0);
    }
    // Action "c" (the type's emissions) has its own check tables: they apply when it failed.
    FailureModelParams& g = p.models[static_cast<std::size_t>(FailureType::kGripper)];
    g.by_action["c"] = {c.evidence_weight, c.cpt_s, c.cpt_f, testing::RandomDistribution(rng, 3, 0.0),
                        testing::RandomDistribution(rng, 3, 0.0), c.next_s, c.next_f, std::nullopt};
    const IsolatorModel model(p, {"box"});
    IsolatorState state(model);
    Plan plan = RandomPlan(rng, 1 + UniformInt(rng, 4), 4);
    if (!plan.back().related) plan.push_back({true, {kGripperEmpty}});  // the failed action relates the gripper
    const bool own_checks = UniformInt(rng, 2) == 1;
    plan.back().own = own_checks;
    own_check_cases += own_checks ? 1 : 0;
    RunPlan(model, plan, &state);
    const int check = UniformInt(rng, 3);
    const IsolationResult flat_before = IsolateFlat(model, state);
    ObserveDetection(model, p.detection_checks[static_cast<std::size_t>(check)], &state);
    const auto nodes = RelatedNodes(plan);
    const int K = static_cast<int>(nodes.size());
    std::vector<double> W = EnumerateHhmmExact(c, kFreshQ0, true, nodes);
    const std::vector<double>& check_s = own_checks ? g.by_action.at("c").check_success : g.check_success;
    const std::vector<double>& check_f = own_checks ? g.by_action.at("c").check_failure : g.check_failure;
    for (std::size_t zmask = 0; zmask < W.size(); ++zmask) {
      W[zmask] *= ((zmask >> K) & 1u) ? check_f[static_cast<std::size_t>(check)] : check_s[static_cast<std::size_t>(check)];
    }
    const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kExact);
    ExpectChainMatches(r, W, K, kPosteriorTol, "case " + std::to_string(k));
    // Flat: the filtered end belief reweighted by the check's likelihood ratio.
    const IsolationResult flat = IsolateFlat(model, state);
    if (flat_before.beliefs.empty()) continue;
    const double q = flat_before.beliefs[0].probability;
    const double fs = (1 - q) * check_s[static_cast<std::size_t>(check)];
    const double ff = q * check_f[static_cast<std::size_t>(check)];
    EXPECT_NEAR(flat.beliefs[0].probability, ff / (fs + ff), 1e-12) << "case " << k;
  }
  EXPECT_GT(own_check_cases, 50);
  // Paper mode's evidence is left as it was; an unknown check is refused.
  const ChainParams c = RandomChain(rng);
  IsolatorParams p = MakeParams(c, true);
  p.detection_checks = {"effect"};
  for (FailureModelParams& m : p.models) m.check_success = m.check_failure = {1.0};
  const IsolatorModel model(p, {"box"});
  IsolatorState state(model);
  RunPlan(model, RandomPlan(rng, 2, 3), &state);
  EXPECT_THROW(ObserveDetection(model, "teleport", &state), std::invalid_argument);
}

TEST(HhmmExactBruteForce, UnrelatedInstancesGetNoNodes) {
  std::mt19937_64 rng(4002);
  const ChainParams c = RandomChain(rng);
  const IsolatorModel model(MakeParams(c, true), {"box"});
  IsolatorState state(model);
  RunPlan(model, RandomPlan(rng, 3, 3), &state);
  for (int i = 0; i < model.num_instances(); ++i) {
    if (i == Gripper(model)) continue;
    EXPECT_TRUE(state.instances()[static_cast<std::size_t>(i)].nodes.empty()) << model.instances()[static_cast<std::size_t>(i)].name;
    EXPECT_TRUE(SolveUpperChain(model, state, i, VerticalMode::kExact).p_failure.empty());
  }
}

TEST(HhmmExactBruteForce, LowerViterbiOnsetIsTheMapOnsetTick) {
  // For each node with ticks, the MAP lower path of the fresh-onset child given
  // x_T = F (by enumeration) starts the fault at the recorded onset tick.
  std::mt19937_64 rng(4003);
  for (int k = 0; k < 100; ++k) {
    const ChainParams c = RandomChain(rng);
    const IsolatorModel model(MakeParams(c, true), {"box"});
    IsolatorState state(model);
    const Plan plan = RandomPlan(rng, 3, 5);
    RunPlan(model, plan, &state);
    const auto& nodes = state.instances()[static_cast<std::size_t>(Gripper(model))].nodes;
    const auto symbols = RelatedNodes(plan);
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const std::vector<int>& y = symbols[n];
      if (y.empty()) continue;
      double best = -1.0;
      int onset = -1;
      testing::ForEachPath(2, static_cast<int>(y.size()), [&](const std::vector<int>& x) {
        if (x.back() != kFailure) return;
        double p = testing::FreshChainProb(c.tick_onset, x);
        for (std::size_t t = 0; t < y.size(); ++t) p *= testing::Emission(c, x[t], y, t);
        if (p > best) {  // random parameters: exact ties have probability 0
          best = p;
          onset = static_cast<int>(std::find(x.begin(), x.end(), kFailure) - x.begin());
        }
      });
      // Tick t (0-based) of action i has time 10 i + 1 + t (RunPlan).
      const double action_start = nodes[n].start_time_s;
      EXPECT_DOUBLE_EQ(nodes[n].onset_time_s, action_start + 1.0 + onset) << "case " << k << " node " << n;
    }
  }
}

// ---------------------------------------------------------------------------
// Paper mode: random models against its definition, by enumeration over z.

TEST(HhmmPaperBruteForce, PosteriorsAndLabelsEqualEnumerationOfMinimumEvidence) {
  std::mt19937_64 rng(4004);
  for (int k = 0; k < 1000; ++k) {
    const ChainParams c = RandomChain(rng);
    const IsolatorModel model(MakeParams(c, true), {"box"});
    IsolatorState state(model);
    const Plan plan = RandomPlan(rng, 1 + UniformInt(rng, 4), 4);
    RunPlan(model, plan, &state);
    const auto nodes = RelatedNodes(plan);
    const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kPaper);
    // <= 32 products of <= 9 factors: 1e-12 leaves two orders of magnitude.
    ExpectChainMatches(r, EnumerateHhmmPaper(c, kFreshQ0, true, nodes), static_cast<int>(nodes.size()),
                       1e-12, "case " + std::to_string(k));
  }
}

// ---------------------------------------------------------------------------
// Several plans.

// With carry_belief, plan 2's z_0 is the filtered belief of plan 1's last node and
// plan 2's first node is entered through A. For a Markov chain that makes plan 2's
// posteriors equal the joint posteriors of those nodes given BOTH plans'
// observations: checked against enumeration over the concatenated chain.
TEST(HhmmCarryOver, SecondPlanPosteriorsEqualConcatenatedChain) {
  std::mt19937_64 rng(4005);
  for (int k = 0; k < 200; ++k) {
    const ChainParams c = RandomChain(rng);
    const IsolatorModel model(MakeParams(c, true), {"box"});
    IsolatorState state(model);
    const Plan plan1 = RandomPlan(rng, 1 + UniformInt(rng, 3), 2);
    const Plan plan2 = RandomPlan(rng, 1 + UniformInt(rng, 3), 2);
    RunPlan(model, plan1, &state);
    RunPlan(model, plan2, &state);
    const auto nodes1 = RelatedNodes(plan1);
    const auto nodes2 = RelatedNodes(plan2);
    const int K1 = static_cast<int>(nodes1.size()), K2 = static_cast<int>(nodes2.size());
    std::vector<std::vector<int>> both = nodes1;
    both.insert(both.end(), nodes2.begin(), nodes2.end());

    const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kExact);
    ASSERT_EQ(r.p_failure.size(), static_cast<std::size_t>(K2));
    const auto joint = Summarise(EnumerateHhmmExact(c, kFreshQ0, true, both), K1 + K2, K1 + 1);
    const auto first = Summarise(EnumerateHhmmExact(c, kFreshQ0, true, nodes1), K1);
    for (int n = 0; n < K2; ++n) {
      EXPECT_NEAR(r.p_failure[static_cast<std::size_t>(n)], joint.p_failure[static_cast<std::size_t>(n)],
                  kPosteriorTol)
          << "case " << k << " plan-2 node " << n + 1;
    }
    // log_evidence of plan 2 is log P(y_plan2 | y_plan1).
    const double expected = std::log(joint.total) - std::log(first.total);
    EXPECT_NEAR(r.log_evidence, expected, LogTol(expected)) << "case " << k;

    // Everything (labels included) equals plan 2 alone with z_0 ~ filtered belief
    // P(z_K1 | y_plan1) from enumeration, node 1 through A.
    const double q_f = first.p_failure.back();
    ExpectChainMatches(r, EnumerateHhmmExact(c, {1.0 - q_f, q_f}, false, nodes2), K2, kPosteriorTol,
                       "case " + std::to_string(k));
  }
}

TEST(HhmmCarryOver, WithoutCarryTheSecondPlanIsFresh) {
  std::mt19937_64 rng(4006);
  for (int k = 0; k < 40; ++k) {
    const ChainParams c = RandomChain(rng);
    const IsolatorModel model(MakeParams(c, false), {"box"});
    IsolatorState state(model);
    RunPlan(model, RandomPlan(rng, 1 + UniformInt(rng, 3), 3), &state);
    const Plan plan2 = RandomPlan(rng, 1 + UniformInt(rng, 3), 3);
    RunPlan(model, plan2, &state);
    const auto nodes2 = RelatedNodes(plan2);
    ExpectChainMatches(SolveUpperChain(model, state, Gripper(model), VerticalMode::kExact),
                       EnumerateHhmmExact(c, kFreshQ0, true, nodes2), static_cast<int>(nodes2.size()),
                       kPosteriorTol, "case " + std::to_string(k));
  }
}

TEST(HhmmCarryOver, PlanWithoutRelatedActionKeepsTheBelief) {
  // Documented in BeginPlan: an instance with no node in the previous plan keeps
  // its z_0 belief, so plan 3 continues plan 1 directly (plan 2 adds nothing).
  std::mt19937_64 rng(4007);
  for (int k = 0; k < 20; ++k) {
    const ChainParams c = RandomChain(rng);
    const IsolatorModel model(MakeParams(c, true), {"box"});
    IsolatorState state(model);
    const Plan plan1 = RandomPlan(rng, 2, 2);
    const Plan plan3 = RandomPlan(rng, 2, 2);
    RunPlan(model, plan1, &state);
    RunPlan(model, Plan{ActionSpec{false, {kGripperEmpty, kGripperEmpty}}}, &state);
    RunPlan(model, plan3, &state);
    const auto nodes1 = RelatedNodes(plan1);
    const auto nodes3 = RelatedNodes(plan3);
    auto both = nodes1;
    both.insert(both.end(), nodes3.begin(), nodes3.end());
    const int K1 = static_cast<int>(nodes1.size()), K3 = static_cast<int>(nodes3.size());
    const auto joint = Summarise(EnumerateHhmmExact(c, kFreshQ0, true, both), K1 + K3, K1 + 1);
    const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kExact);
    ASSERT_EQ(r.p_failure.size(), static_cast<std::size_t>(K3));
    for (int n = 0; n < K3; ++n) {
      EXPECT_NEAR(r.p_failure[static_cast<std::size_t>(n)], joint.p_failure[static_cast<std::size_t>(n)],
                  kPosteriorTol)
          << "case " << k << " node " << n + 1;
    }
  }
}

TEST(HhmmCarryOver, ResetStartsAFreshEpisode) {
  std::mt19937_64 rng(4008);
  const ChainParams c = RandomChain(rng);
  const IsolatorModel model(MakeParams(c, true), {"box"});
  IsolatorState state(model);
  RunPlan(model, RandomPlan(rng, 3, 3), &state);
  state.Reset();
  EXPECT_EQ(state.num_plans(), 0);
  const Plan plan = RandomPlan(rng, 3, 3);
  RunPlan(model, plan, &state);
  const auto nodes = RelatedNodes(plan);
  ExpectChainMatches(SolveUpperChain(model, state, Gripper(model), VerticalMode::kExact),
                     EnumerateHhmmExact(c, kFreshQ0, true, nodes), static_cast<int>(nodes.size()),
                     kPosteriorTol, "after Reset");
}

// ---------------------------------------------------------------------------
// Paper mode, by hand. Gripper CPTs (symbols idle, holding, weak, empty):
//   P(y | S) = [0.1, 0.6, 0.2, 0.1],  P(y | F) = [0.1, 0.1, 0.3, 0.5].
// Paper evidence of a node: e(z) = min over its ticks of P(y_t | z), the same for
// either predecessor; an action without ticks gives e = 1.

ChainParams HandChain(double prior, double onset, double recovery) {
  ChainParams c;
  c.prior = prior;
  c.onset = onset;
  c.recovery = recovery;
  c.tick_onset = 0.2;  // unused by paper mode
  c.cpt_s = {0.1, 0.6, 0.2, 0.1, 0.0, 0.0};  // closed_empty and off_command unused here
  c.cpt_f = {0.1, 0.1, 0.3, 0.5, 0.0, 0.0};
  return c;
}

// log-space results of a handful of operations on O(1) numbers: 1e-12.
constexpr double kHandTol = 1e-12;

TEST(HhmmPaperByHand, TwoNodesThreeTicksEach) {
  // prior 0.2, onset 0.5, recovery 0.5.
  // Node 1: holding, holding, weak: e1(S) = min(.6,.6,.2) = .2 (from "weak"),
  //                                 e1(F) = min(.1,.1,.3) = .1 (from "holding").
  // Node 2: empty x3:               e2(S) = .1, e2(F) = .5.
  // Joint P(z1, z2) * e:
  //   SS: .8*.2 * .5*.1 = .16 * .05 = .008
  //   SF: .16 * .5*.5          = .04
  //   FS: .2*.1 * .5*.1 = .02 * .05 = .001
  //   FF: .02 * .5*.5          = .005
  // Total .054: P(z1 = F) = .006/.054 = 1/9, P(z2 = F) = .045/.054 = 5/6.
  // Viterbi: SF (.04) -> labels S, F.
  const ChainParams c = HandChain(0.2, 0.5, 0.5);
  const IsolatorModel model(MakeParams(c, true), {"box"});
  IsolatorState state(model);
  RunPlan(model,
          {ActionSpec{true, {kGripperHolding, kGripperHolding, kGripperWeak}},
           ActionSpec{false, {kGripperHolding}},  // unrelated: no node, no evidence
           ActionSpec{true, {kGripperEmpty, kGripperEmpty, kGripperEmpty}}},
          &state);
  const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kPaper);
  ASSERT_EQ(r.p_failure.size(), 2u);
  EXPECT_NEAR(r.p_failure[0], 1.0 / 9.0, kHandTol);
  EXPECT_NEAR(r.p_failure[1], 5.0 / 6.0, kHandTol);
  EXPECT_THAT(r.labels, ::testing::ElementsAre(kSuccess, kFailure));
  EXPECT_NEAR(r.log_evidence, std::log(0.054), kHandTol);

  // isolateModels: the failure-labelled node 2 (action index 2) reaches 0.5.
  const IsolationResult iso = Isolate(model, state, VerticalMode::kPaper);
  ASSERT_EQ(iso.candidates.size(), 1u);
  EXPECT_EQ(iso.candidates[0].name, "Gripper(Robot)");
  EXPECT_NEAR(iso.candidates[0].probability, 5.0 / 6.0, kHandTol);
  EXPECT_EQ(iso.candidates[0].onset_action, 2);
}

TEST(HhmmPaperByHand, PersistentFaultThroughAnActionWithoutTicks) {
  // prior 0.2, onset 0.5, recovery 0 (A(F, S) = 0: a fault never clears).
  // Node 1: holding x3: e1(S) = .6, e1(F) = .1.
  // Node 2: no ticks:   e2 = 1.
  // Node 3: empty, weak: e3(S) = min(.1,.2) = .1, e3(F) = min(.5,.3) = .3.
  //   SSS: .8*.6 * .5 * .5*.1 = .48 * .025 = .012
  //   SSF: .48 * .5 * .5*.3          = .036
  //   SFS: .48 * .5 * 0              = 0
  //   SFF: .48 * .5 * 1*.3           = .072
  //   FSS, FSF, FFS: contain F -> S  = 0
  //   FFF: .2*.1 * 1 * 1*.3          = .006
  // Total .126: P(z1=F) = .006/.126 = 1/21, P(z2=F) = .078/.126 = 13/21,
  // P(z3=F) = .114/.126 = 19/21. Viterbi: SFF (.072).
  const ChainParams c = HandChain(0.2, 0.5, 0.0);
  const IsolatorModel model(MakeParams(c, true), {"box"});
  IsolatorState state(model);
  RunPlan(model,
          {ActionSpec{true, {kGripperHolding, kGripperHolding, kGripperHolding}},
           ActionSpec{true, {}},
           ActionSpec{true, {kGripperEmpty, kGripperWeak}}},
          &state);
  const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kPaper);
  ASSERT_EQ(r.p_failure.size(), 3u);
  EXPECT_NEAR(r.p_failure[0], 1.0 / 21.0, kHandTol);
  EXPECT_NEAR(r.p_failure[1], 13.0 / 21.0, kHandTol);
  EXPECT_NEAR(r.p_failure[2], 19.0 / 21.0, kHandTol);
  EXPECT_THAT(r.labels, ::testing::ElementsAre(kSuccess, kFailure, kFailure));
  EXPECT_NEAR(r.log_evidence, std::log(0.126), kHandTol);

  const IsolationResult iso = Isolate(model, state, VerticalMode::kPaper);
  ASSERT_EQ(iso.candidates.size(), 1u);
  EXPECT_NEAR(iso.candidates[0].probability, 19.0 / 21.0, kHandTol);
  EXPECT_EQ(iso.candidates[0].onset_action, 1);
  // The fault starts in the tick-less node 2 from a success predecessor: its onset
  // is that action's start (10 * 1 in RunPlan), there being no tick to place it at.
  EXPECT_DOUBLE_EQ(iso.candidates[0].onset_time_s, 10.0);
}

TEST(HhmmPaperByHand, SingleTickEvidenceIsTheEmissionItself) {
  // prior 0.2, one node, one tick "empty": S: .8*.1 = .08, F: .2*.5 = .1.
  // P(z1 = F) = .1/.18 = 5/9, label F. The per-tick minimum of one tick is the
  // emission, so exact mode agrees except for the onset factor:
  // exact e(S, F) = P(y | x_1 = F) = .5 given x_T = F with T = 1, the same here.
  const ChainParams c = HandChain(0.2, 0.5, 0.5);
  const IsolatorModel model(MakeParams(c, true), {"box"});
  IsolatorState state(model);
  RunPlan(model, {ActionSpec{true, {kGripperEmpty}}}, &state);
  for (VerticalMode mode : {VerticalMode::kPaper, VerticalMode::kExact}) {
    const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), mode);
    ASSERT_EQ(r.p_failure.size(), 1u);
    EXPECT_NEAR(r.p_failure[0], 5.0 / 9.0, kHandTol) << VerticalModeKey(mode);
    EXPECT_THAT(r.labels, ::testing::ElementsAre(kFailure)) << VerticalModeKey(mode);
    EXPECT_NEAR(r.log_evidence, std::log(0.18), kHandTol) << VerticalModeKey(mode);
  }
}

// ---------------------------------------------------------------------------
// Evidence weight w: exact mode multiplies each tick's log-emission by w.

TEST(HhmmEvidenceWeight, OneIsTheIndependentTickModelBitForBit) {
  // w = 1: the exact evidence of a node whose fault state does not change is the
  // plain sum of the untempered log-emissions, with no rounding difference (w * l
  // is l for w = 1), so every result from before the weight existed is unchanged.
  std::mt19937_64 rng(4009);
  for (int k = 0; k < 50; ++k) {
    ChainParams c = RandomChain(rng);
    c.evidence_weight = 1.0;
    c.next_s.clear();  // independent emissions
    c.next_f.clear();
    const IsolatorModel model(MakeParams(c, true), {"box"});
    IsolatorState state(model);
    const Plan plan = RandomPlan(rng, 3, 5);
    RunPlan(model, plan, &state);
    const auto& nodes = state.instances()[static_cast<std::size_t>(Gripper(model))].nodes;
    const auto symbols = RelatedNodes(plan);
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (symbols[n].empty()) continue;
      double sum_s = 0.0, sum_f = 0.0;
      for (int y : symbols[n]) {
        sum_s += model.log_emission_success(FailureType::kGripper, y);
        sum_f += model.log_emission_failure(FailureType::kGripper, y);
      }
      EXPECT_EQ(nodes[n].log_evidence_exact[kSuccess][kSuccess], sum_s) << "case " << k;
      EXPECT_EQ(nodes[n].log_evidence_exact[kFailure][kFailure], sum_f) << "case " << k;
    }
  }
}

TEST(HhmmEvidenceWeight, SmallerWeightTempersASaturatedPosterior) {
  // One node, 30 ticks of "weak": P(weak | S) = 0.1, P(weak | F) = 0.3, a
  // likelihood ratio of 3. tick_onset = 1: a fault starting in the node is active
  // from its first tick, so e(S, F) = 0.3^(30 w) and e(S, S) = 0.1^(30 w), and
  //   P(z_1 = F) = prior 3^(30 w) / (prior 3^(30 w) + 1 - prior).
  // prior 0.05: w = 1 gives 1 / (1 + 19 / 3^30) = 1 - 9.2e-14 (saturated);
  // w = 1/30 counts the run once: 0.15 / (0.15 + 0.95) = 3/22.
  ChainParams c;
  c.prior = 0.05;
  c.onset = 0.5;
  c.recovery = 0.5;
  c.tick_onset = 1.0;
  c.cpt_s = {0.1, 0.6, 0.1, 0.2, 0.0, 0.0};  // closed_empty and off_command unused here
  c.cpt_f = {0.1, 0.2, 0.3, 0.4, 0.0, 0.0};
  const Plan plan{ActionSpec{true, std::vector<int>(30, kGripperWeak)}};
  const auto posterior = [&](double w) {
    c.evidence_weight = w;
    const IsolatorModel model(MakeParams(c, true), {"box"});
    IsolatorState state(model);
    RunPlan(model, plan, &state);
    const UpperChainResult r = SolveUpperChain(model, state, Gripper(model), VerticalMode::kExact);
    return r.p_failure.at(0);
  };
  // 30 log-space additions of O(1) terms: relative error ~ 30 eps |log| ~ 1e-13
  // on the odds, times P (1 - P) <= 1/4 on the probability: kHandTol holds.
  const double saturated = posterior(1.0);
  EXPECT_NEAR(saturated, 1.0 / (1.0 + 19.0 / std::pow(3.0, 30)), kHandTol);
  EXPECT_GT(saturated, 1.0 - 1e-12);
  EXPECT_NEAR(posterior(1.0 / 30.0), 3.0 / 22.0, kHandTol);
}

TEST(HhmmEvidenceWeight, PaperModeIgnoresTheWeight) {
  // Paper mode's evidence is the minimum observation probability, untempered:
  // the same plan under w = 1 and w = 0.2 gives identical paper results.
  std::mt19937_64 rng(4010);
  for (int k = 0; k < 50; ++k) {
    ChainParams c = RandomChain(rng);
    const Plan plan = RandomPlan(rng, 1 + UniformInt(rng, 4), 4);
    c.evidence_weight = 1.0;
    const IsolatorModel untempered(MakeParams(c, true), {"box"});
    c.evidence_weight = 0.2;
    const IsolatorModel tempered(MakeParams(c, true), {"box"});
    IsolatorState a(untempered), b(tempered);
    RunPlan(untempered, plan, &a);
    RunPlan(tempered, plan, &b);
    const UpperChainResult ra = SolveUpperChain(untempered, a, Gripper(untempered), VerticalMode::kPaper);
    const UpperChainResult rb = SolveUpperChain(tempered, b, Gripper(tempered), VerticalMode::kPaper);
    EXPECT_EQ(ra.p_failure, rb.p_failure) << "case " << k;
    EXPECT_EQ(ra.labels, rb.labels) << "case " << k;
    EXPECT_EQ(ra.log_evidence, rb.log_evidence) << "case " << k;
  }
}

}  // namespace
}  // namespace faultline::isolation
