// isolateModels behaviour through Isolate(), and Replay() of a hand-built trace.
#include "faultline/isolation/isolator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "faultline/isolation/trace.h"

namespace faultline::isolation {
namespace {

using ::testing::ElementsAre;
using ::testing::UnorderedElementsAre;

// Objects: box (0), cup (1). "pick(o)" relates Vision(o) and the gripper;
// "place" the gripper only. Vision(cup), Localization and External are never
// related to any action used here.
IsolatorParams TableParams(double threshold = 0.5) {
  IsolatorParams p;
  p.threshold = threshold;
  p.relations["pick"] = {Relation{FailureType::kVision, 0}, Relation{FailureType::kGripper, -1}};
  p.relations["place"] = {Relation{FailureType::kGripper, -1}};
  for (FailureType t : kAllFailureTypes) {
    FailureModelParams& m = p.models[static_cast<std::size_t>(t)];
    const auto n = static_cast<std::size_t>(NumSymbols(t));
    m.cpt_success.assign(n, 1.0 / static_cast<double>(n));
    m.cpt_failure.assign(n, 1.0 / static_cast<double>(n));
  }
  // idle, holding, weak, empty, closed_empty, off_command (no tick here has it)
  p.models[static_cast<std::size_t>(FailureType::kGripper)].cpt_success = {0.25, 0.65, 0.05, 0.03, 0.02, 0.0};
  p.models[static_cast<std::size_t>(FailureType::kGripper)].cpt_failure = {0.25, 0.05, 0.20, 0.40, 0.10, 0.0};
  // unobserved, detected, displaced, unrecognised, missing
  p.models[static_cast<std::size_t>(FailureType::kVision)].cpt_success = {0.2, 0.7, 0.05, 0.03, 0.02};
  p.models[static_cast<std::size_t>(FailureType::kVision)].cpt_failure = {0.2, 0.05, 0.15, 0.2, 0.4};
  return p;
}

const Eigen::Vector3d kBoxAt(0.5, 0.0, 0.0);

// One tick: the hand should hold the cup (so the box stays in view) and does
// (hand_ok) or is empty; the box is detected where expected (box_ok) or missing.
TickEvent MakeTick(bool hand_ok, bool box_ok, double time_s) {
  TickEvent e;
  e.observation.time_s = time_s;
  e.expectation.holding = 1;
  e.expectation.objects.push_back(ExpectedObject{0, kBoxAt, true, true});
  if (hand_ok) {
    e.observation.handempty = false;
    e.observation.holding = 1;
    e.observation.grip_force_N = 5.0;
  }
  if (box_ok) {
    ObjectPercept d;
    d.object = 0;
    d.p_W = kBoxAt;
    d.score = 0.9;
    e.observation.objects.push_back(d);
  }
  return e;
}

struct Scenario {
  bool hand_ok_in_failed_action = true;
  bool box_ok_in_failed_action = true;
  int failed_ticks = 5;
};

// pick(box) succeeds for 5 ticks, then pick(box) fails.
std::vector<TraceEvent> ScenarioEvents(const Scenario& sc) {
  std::vector<TraceEvent> ev;
  ev.push_back(PlanStartEvent{});
  ev.push_back(ActionStartEvent{0, "pick", {"box"}, 0.0});
  for (int t = 0; t < 5; ++t) ev.push_back(MakeTick(true, true, 0.1 * (t + 1)));
  ev.push_back(ActionEndEvent{0, ActionStatus::kSuccess, 1.0, {}});
  ev.push_back(ActionStartEvent{1, "pick", {"box"}, 1.0});
  for (int t = 0; t < sc.failed_ticks; ++t) {
    ev.push_back(MakeTick(sc.hand_ok_in_failed_action, sc.box_ok_in_failed_action, 1.0 + 0.1 * (t + 1)));
  }
  ev.push_back(ActionEndEvent{1, ActionStatus::kFailure, 2.0, {}});
  return ev;
}

// Drives the isolator directly (not through Replay).
void Drive(const IsolatorModel& model, const std::vector<TraceEvent>& events, IsolatorState* state) {
  for (const TraceEvent& e : events) {
    if (std::holds_alternative<PlanStartEvent>(e)) {
      BeginPlan(model, state);
    } else if (const auto* s = std::get_if<ActionStartEvent>(&e)) {
      std::vector<int> args;
      for (const std::string& a : s->args) args.push_back(model.ObjectIndex(a));
      BeginAction(model, s->index, s->action, args, s->time_s, state);
    } else if (const auto* t = std::get_if<TickEvent>(&e)) {
      Update(model, t->observation, t->expectation, state);
    } else {
      EndAction(model, std::get<ActionEndEvent>(e).time_s, state);
    }
  }
}

IsolationResult RunScenario(const IsolatorModel& model, const Scenario& sc, VerticalMode mode = VerticalMode::kExact) {
  IsolatorState state(model);
  Drive(model, ScenarioEvents(sc), &state);
  return Isolate(model, state, mode);
}

std::vector<std::string> Names(const std::vector<ModelBelief>& beliefs) {
  std::vector<std::string> out;
  for (const ModelBelief& b : beliefs) out.push_back(b.name);
  return out;
}

void ExpectWellFormed(const IsolationResult& r) {
  EXPECT_TRUE(std::is_sorted(r.beliefs.begin(), r.beliefs.end(),
                             [](const ModelBelief& a, const ModelBelief& b) { return a.probability > b.probability; }));
  for (const ModelBelief& c : r.candidates) {
    EXPECT_TRUE(c.isolated);
    EXPECT_GE(c.probability, r.threshold);
  }
  int isolated = 0;
  for (const ModelBelief& b : r.beliefs) isolated += b.isolated ? 1 : 0;
  EXPECT_EQ(static_cast<std::size_t>(isolated), r.candidates.size());
}

TEST(IsolateModels, ClearGripperFailureIsTheTopCandidate) {
  // Exact mode: five "empty" ticks multiply up. (Paper mode's evidence is a
  // per-interval minimum that does not grow with the number of ticks; it is
  // checked by hand in hhmm_bruteforce_test.cc.)
  const IsolatorModel model(TableParams(), {"box", "cup"});
  {
    const IsolationResult r = RunScenario(model, {false, true, 5}, VerticalMode::kExact);
    ExpectWellFormed(r);
    ASSERT_EQ(r.candidates.size(), 1u);
    const ModelBelief& top = r.candidates[0];
    EXPECT_EQ(top.name, "Gripper(Robot)");
    EXPECT_GT(top.probability, 0.9);
    EXPECT_EQ(top.onset_action, 1);
    ASSERT_EQ(top.nodes.size(), 2u);
    EXPECT_FALSE(top.nodes[0].labelled_failure);
    EXPECT_TRUE(top.nodes[1].labelled_failure);
    // Vision(box) had its evidence (detected throughout) and stays low.
    EXPECT_THAT(Names(r.beliefs), ElementsAre("Gripper(Robot)", "Vision(box)"));
    EXPECT_LT(r.beliefs[1].nodes[1].p_failure, 0.1);
  }
}

TEST(IsolateModels, TwoSimultaneousFaultsAreBothCandidates) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  const IsolationResult r = RunScenario(model, {false, false, 5});
  ExpectWellFormed(r);
  EXPECT_THAT(Names(r.candidates), UnorderedElementsAre("Gripper(Robot)", "Vision(box)"));
  for (const ModelBelief& c : r.candidates) EXPECT_GT(c.probability, 0.5) << c.name;
}

TEST(IsolateModels, NeverRelatedModelsHaveNoBelief) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  const IsolationResult r = RunScenario(model, {false, false, 5});
  for (const char* name : {"Vision(cup)", "Localization(Robot)", "ExternalEvent"}) {
    EXPECT_THAT(Names(r.beliefs), ::testing::Not(::testing::Contains(name)));
  }
  EXPECT_EQ(r.beliefs.size(), 2u);
}

TEST(IsolateModels, NoFaultNoCandidate) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  const IsolationResult r = RunScenario(model, {true, true, 5});
  ExpectWellFormed(r);
  EXPECT_TRUE(r.candidates.empty());
  EXPECT_EQ(r.beliefs.size(), 2u);
}

// The highest posterior among failure-labelled nodes (0 when none).
double LabelledMax(const ModelBelief& b) {
  double p = 0.0;
  for (const NodeBelief& n : b.nodes) {
    if (n.labelled_failure) p = std::max(p, n.p_failure);
  }
  return p;
}

TEST(IsolateModels, ThresholdIsInclusiveAndRespected) {
  // Two empty ticks: a failure-labelled gripper node with a moderate posterior.
  // The posteriors do not depend on the threshold, so p is bitwise the same under
  // every threshold.
  const Scenario sc{false, true, 2};
  const IsolationResult base = RunScenario(IsolatorModel(TableParams(0.5), {"box", "cup"}), sc);
  ASSERT_FALSE(base.beliefs.empty());
  ASSERT_EQ(base.beliefs[0].name, "Gripper(Robot)");
  ASSERT_GT(LabelledMax(base.beliefs[0]), 0.0);  // a failure-labelled node
  const double p = base.beliefs[0].probability;  // exact mode's threshold test reads it
  ASSERT_LT(p, 1.0);

  const IsolationResult at = RunScenario(IsolatorModel(TableParams(p), {"box", "cup"}), sc);
  EXPECT_EQ(at.threshold, p);
  EXPECT_THAT(Names(at.candidates), ElementsAre("Gripper(Robot)"));

  const double above = std::nextafter(p, 2.0);
  const IsolationResult over = RunScenario(IsolatorModel(TableParams(above), {"box", "cup"}), sc);
  EXPECT_TRUE(over.candidates.empty());
  ASSERT_FALSE(over.beliefs.empty());
  EXPECT_EQ(over.beliefs[0].probability, p);
  EXPECT_FALSE(over.beliefs[0].isolated);
}

TEST(IsolateModels, OnlyFailureLabelledNodesCountForTheThreshold) {
  // One empty tick: the gripper's last node has a posterior of ~0.35 but Viterbi
  // labels it success; a threshold below that posterior still isolates nothing,
  // while ModelBelief::probability (exact mode: that some node failed, at least the
  // highest node posterior) reports it.
  const Scenario sc{false, true, 1};
  const IsolationResult base = RunScenario(IsolatorModel(TableParams(0.5), {"box", "cup"}), sc);
  ASSERT_EQ(base.beliefs[0].name, "Gripper(Robot)");
  const ModelBelief& g = base.beliefs[0];
  ASSERT_EQ(g.nodes.size(), 2u);
  ASSERT_FALSE(g.nodes[1].labelled_failure);
  EXPECT_GE(g.probability, std::max(g.nodes[0].p_failure, g.nodes[1].p_failure));
  const double below = 0.5 * g.nodes[1].p_failure;
  const IsolationResult r = RunScenario(IsolatorModel(TableParams(below), {"box", "cup"}), sc);
  EXPECT_TRUE(r.candidates.empty());
  EXPECT_EQ(r.beliefs[0].onset_action, -1);
}

// A check about an object the failed action does not relate (the monitor's `seen` watches every
// object in view) relates that object's Vision model to the failed action: one node without
// ticks, evidence 1, then the check's factor. Its posterior is the prior times the check's
// likelihood, normalised: 0.1 * 0.7 / (0.1 * 0.7 + 0.9 * 0.2) = 0.28.
TEST(ObserveDetection, TheCheckedObjectsVisionModelIsRelatedToTheFailedAction) {
  IsolatorParams p = TableParams(0.5);
  p.detection_checks = {"effect", "seen"};
  for (FailureModelParams& m : p.models) {
    m.check_success = {0.8, 0.2};
    m.check_failure = {0.3, 0.7};
  }
  p.models[static_cast<std::size_t>(FailureType::kVision)].prior_failure = 0.1;
  const IsolatorModel model(p, {"box", "cup"});
  const int cup = model.InstanceIndex(FailureType::kVision, 1);
  const int box = model.InstanceIndex(FailureType::kVision, 0);
  for (const int named : {1, 0, kNoObject}) {
    SCOPED_TRACE(named);
    IsolatorState state(model);
    BeginAction(model, 0, "pick", std::vector<int>{0}, 0.0, &state);
    Update(model, MakeTick(true, true, 0.1).observation, MakeTick(true, true, 0.1).expectation, &state);
    EndAction(model, 0.2, &state);
    ObserveDetection(model, "seen", &state, named);
    const InstanceState& s = state.instances()[static_cast<std::size_t>(cup)];
    EXPECT_EQ(state.instances()[static_cast<std::size_t>(box)].nodes.size(), 1u);  // related already
    if (named != 1) {
      EXPECT_TRUE(s.nodes.empty());
      continue;
    }
    ASSERT_EQ(s.nodes.size(), 1u);
    EXPECT_EQ(s.nodes[0].action_index, 0);
    EXPECT_EQ(s.nodes[0].num_ticks, 0);
    EXPECT_EQ(s.nodes[0].end_time_s, 0.2);
    EXPECT_THAT(state.last_related(), ::testing::Contains(cup));
    const UpperChainResult chain = SolveUpperChain(model, state, cup, VerticalMode::kExact);
    EXPECT_NEAR(chain.p_failure[0], 0.28, 1e-12);
    EXPECT_NEAR(chain.p_any_failure, 0.28, 1e-12);
    const IsolationResult r = Isolate(model, state, VerticalMode::kExact);
    EXPECT_TRUE(std::any_of(r.beliefs.begin(), r.beliefs.end(), [](const ModelBelief& b) { return b.name == "Vision(cup)"; }));
  }
}

// A step after the detection (the diagnostic look) is evidence for the nodes before it, never
// a cause: its node, which carries the onset hazard even without evidence, does not count
// towards the probability, the threshold or the onset, in either mode. In exact mode the
// detection also means some model failed: the beliefs are conditioned on it.
TEST(IsolateModels, NodesAfterTheDetectionAreEvidenceNotCandidates) {
  const IsolatorModel model(TableParams(0.5), {"box", "cup"});
  const auto find = [](const IsolationResult& r, const std::string& name) {
    return *std::find_if(r.beliefs.begin(), r.beliefs.end(), [&](const ModelBelief& b) { return b.name == name; });
  };
  for (VerticalMode mode : {VerticalMode::kExact, VerticalMode::kPaper}) {
    SCOPED_TRACE(VerticalModeKey(mode));
    const bool exact = mode == VerticalMode::kExact;
    IsolatorState state(model);
    BeginAction(model, 0, "pick", std::vector<int>{0}, 0.0, &state);
    Update(model, MakeTick(true, true, 0.1).observation, MakeTick(true, true, 0.1).expectation, &state);
    EndAction(model, 0.2, &state);
    EXPECT_FALSE(Isolate(model, state, mode).detected);
    ObserveDetection(model, "effect", &state);  // TableParams has no checks: it only marks
    EXPECT_TRUE(state.detected());
    EXPECT_TRUE(IsolateFlat(model, state).detected);
    EXPECT_TRUE(IsolateRelationOnly(model, state).detected);
    BeginAction(model, 1, "place", {}, 0.3, &state);  // the gripper only, no tick: no evidence
    EndAction(model, 0.4, &state);
    const IsolationResult r = Isolate(model, state, mode);
    EXPECT_TRUE(r.detected);
    const ModelBelief g = find(r, "Gripper(Robot)");
    const ModelBelief v = find(r, "Vision(box)");
    ASSERT_EQ(g.nodes.size(), 2u);  // the step after the detection is still listed
    ASSERT_EQ(v.nodes.size(), 1u);
    EXPECT_GT(g.nodes[1].p_failure, g.nodes[0].p_failure);  // the onset hazard
    EXPECT_NE(g.onset_action, 1);
    // One candidate node each: P(some candidate node failed) is that node's posterior.
    const double pg = g.nodes[0].p_failure;
    const double pv = v.nodes[0].p_failure;
    if (exact) {
      // p_any_failure comes from the all-success path, the node posterior from the marginal:
      // two log-space sums of a few O(1) terms, equal to ~1e-14.
      const double some = 1.0 - (1.0 - pg) * (1.0 - pv);
      EXPECT_NEAR(g.probability, pg / some, 1e-12);
      EXPECT_NEAR(v.probability, pv / some, 1e-12);
    } else {
      EXPECT_EQ(g.probability, pg);
      EXPECT_EQ(v.probability, pv);
    }
    // Without the detection mark the same steps make the later node a candidate, and nothing
    // is conditioned.
    IsolatorState unmarked(model);
    BeginAction(model, 0, "pick", std::vector<int>{0}, 0.0, &unmarked);
    Update(model, MakeTick(true, true, 0.1).observation, MakeTick(true, true, 0.1).expectation, &unmarked);
    EndAction(model, 0.2, &unmarked);
    BeginAction(model, 1, "place", {}, 0.3, &unmarked);
    EndAction(model, 0.4, &unmarked);
    EXPECT_FALSE(unmarked.detected());
    const ModelBelief gu = find(Isolate(model, unmarked, mode), "Gripper(Robot)");
    if (exact) {
      EXPECT_GE(gu.probability, gu.nodes[1].p_failure);  // some of two nodes failed
    } else {
      EXPECT_EQ(gu.probability, std::max(gu.nodes[0].p_failure, gu.nodes[1].p_failure));
    }
    EXPECT_GT(gu.probability, pg);
  }
}

void ExpectIdentical(const IsolationResult& a, const IsolationResult& b) {
  ASSERT_EQ(a.beliefs.size(), b.beliefs.size());
  EXPECT_EQ(Names(a.candidates), Names(b.candidates));
  for (std::size_t i = 0; i < a.beliefs.size(); ++i) {
    const ModelBelief& x = a.beliefs[i];
    const ModelBelief& y = b.beliefs[i];
    EXPECT_EQ(x.instance, y.instance);
    EXPECT_EQ(x.probability, y.probability);  // bitwise
    EXPECT_EQ(x.isolated, y.isolated);
    EXPECT_EQ(x.onset_action, y.onset_action);
    EXPECT_EQ(x.onset_time_s, y.onset_time_s);
    EXPECT_EQ(x.log_evidence, y.log_evidence);
    ASSERT_EQ(x.nodes.size(), y.nodes.size());
    for (std::size_t n = 0; n < x.nodes.size(); ++n) {
      EXPECT_EQ(x.nodes[n].p_failure, y.nodes[n].p_failure);
      EXPECT_EQ(x.nodes[n].labelled_failure, y.nodes[n].labelled_failure);
    }
  }
}

TEST(IsolateModels, DeterministicForIdenticalInputs) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  const Scenario sc{false, false, 3};
  ExpectIdentical(RunScenario(model, sc), RunScenario(model, sc));
  // And Isolate twice on one state (it does not modify the state).
  IsolatorState state(model);
  Drive(model, ScenarioEvents(sc), &state);
  ExpectIdentical(Isolate(model, state, VerticalMode::kExact), Isolate(model, state, VerticalMode::kExact));
  ExpectIdentical(Isolate(model, state, VerticalMode::kPaper), Isolate(model, state, VerticalMode::kPaper));
}

TEST(UpdateSymbols, EqualsUpdateWithTheSymbolsTheFeaturesCompute) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  IsolatorState by_tick(model), by_symbol(model);
  for (IsolatorState* state : {&by_tick, &by_symbol}) {
    for (const TraceEvent& e : ScenarioEvents({false, false, 4})) {
      if (std::holds_alternative<PlanStartEvent>(e)) {
        BeginPlan(model, state);
      } else if (const auto* s = std::get_if<ActionStartEvent>(&e)) {
        BeginAction(model, s->index, s->action, std::vector<int>{model.ObjectIndex(s->args.at(0))}, s->time_s, state);
      } else if (const auto* t = std::get_if<TickEvent>(&e)) {
        if (state == &by_tick) {
          Update(model, t->observation, t->expectation, state);
          continue;
        }
        std::vector<int> symbols;
        for (int i : state->active()) {
          const ModelInstance& inst = model.instances()[static_cast<std::size_t>(i)];
          symbols.push_back(ComputeFeature(inst.type, inst.object, t->observation, t->expectation, model.params().features));
        }
        UpdateSymbols(model, symbols, t->observation.time_s, state);
      } else {
        EndAction(model, std::get<ActionEndEvent>(e).time_s, state);
      }
    }
  }
  const IsolationResult a = Isolate(model, by_tick, VerticalMode::kExact);
  const IsolationResult b = Isolate(model, by_symbol, VerticalMode::kExact);
  ASSERT_EQ(Names(a.beliefs), Names(b.beliefs));
  for (std::size_t k = 0; k < a.beliefs.size(); ++k) {
    EXPECT_EQ(a.beliefs[k].probability, b.beliefs[k].probability);  // the same arithmetic
    EXPECT_EQ(a.beliefs[k].onset_time_s, b.beliefs[k].onset_time_s);
  }
}

// The running belief of an open node is the vertical transition taken now: at the action's
// last tick it equals Isolate's posterior of that node after EndAction (the last node's
// filtered belief is its smoothed one). Same arithmetic in another order: 1e-12.
TEST(RunningFailureProbability, AtTheLastTickEqualsTheEndedNodesPosterior) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  IsolatorState state(model);
  std::vector<double> running;  // Gripper(Robot)'s, at the last tick of each action
  const int gripper = model.InstanceIndex(FailureType::kGripper);
  for (const TraceEvent& e : ScenarioEvents({false, true, 4})) {
    if (std::holds_alternative<PlanStartEvent>(e)) {
      BeginPlan(model, &state);
    } else if (const auto* s = std::get_if<ActionStartEvent>(&e)) {
      BeginAction(model, s->index, s->action, std::vector<int>{model.ObjectIndex(s->args.at(0))}, s->time_s, &state);
    } else if (const auto* t = std::get_if<TickEvent>(&e)) {
      Update(model, t->observation, t->expectation, &state);
    } else {
      running.push_back(RunningFailureProbability(model, state, gripper));
      EndAction(model, std::get<ActionEndEvent>(e).time_s, &state);
      const IsolationResult r = Isolate(model, state, VerticalMode::kExact);
      const auto it = std::find_if(r.beliefs.begin(), r.beliefs.end(),
                                   [&](const ModelBelief& b) { return b.instance == gripper; });
      ASSERT_NE(it, r.beliefs.end());
      EXPECT_NEAR(running.back(), it->nodes.back().p_failure, 1e-12);
      EXPECT_NEAR(RunningFailureProbability(model, state, gripper), it->nodes.back().p_failure, 1e-12);
    }
  }
  ASSERT_EQ(running.size(), 2u);
  EXPECT_LT(running[0], 0.5);  // the successful pick
  EXPECT_GT(running[1], 0.5);  // the hand empty throughout the failed one
}

TEST(UpdateSymbols, RefusesAWrongCountASymbolOutsideItsAlphabetAndTicksOutsideAnAction) {
  const IsolatorModel model(TableParams(), {"box"});
  IsolatorState state(model);
  EXPECT_THROW(UpdateSymbols(model, std::vector<int>{1, 1}, 0.0, &state), std::logic_error);
  BeginAction(model, 0, "pick", std::vector<int>{0}, 0.0, &state);  // Vision(box), Gripper
  ASSERT_EQ(state.active().size(), 2u);
  EXPECT_THROW(UpdateSymbols(model, std::vector<int>{1}, 0.1, &state), std::invalid_argument);
  try {
    UpdateSymbols(model, std::vector<int>{1, kNumGripperSymbols}, 0.1, &state);
    FAIL() << "accepted a gripper symbol outside the alphabet";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("Gripper(Robot)"));
  }
  // Nothing was counted by the refused calls.
  for (int i : state.active()) EXPECT_EQ(state.instances()[static_cast<std::size_t>(i)].nodes.back().num_ticks, 0);
}

TEST(IsolatorRelations, RepeatedObjectArgumentMakesOneNodePerAction) {
  // isolator.h: "one node n = 1..K per plan step related to i". An action whose
  // two object arguments name the same object (stack(box, box), or a relation
  // table that lists Vision for two arguments) relates Vision(box) once, so it
  // must get exactly one node, and each tick must be counted once.
  IsolatorParams p = TableParams();
  p.relations["stack"] = {Relation{FailureType::kVision, 0}, Relation{FailureType::kVision, 1}};
  const IsolatorModel model(p, {"box", "cup"});
  IsolatorState state(model);
  const std::vector<int> args{0, 0};
  BeginAction(model, 0, "stack", args, 0.0, &state);
  const TickEvent tick = MakeTick(true, false, 0.1);
  Update(model, tick.observation, tick.expectation, &state);
  EndAction(model, 1.0, &state);
  const InstanceState& vision = state.instances()[static_cast<std::size_t>(model.InstanceIndex(FailureType::kVision, 0))];
  ASSERT_EQ(vision.nodes.size(), 1u);
  EXPECT_EQ(vision.nodes[0].num_ticks, 1);
}

TEST(IsolatorRelations, CallOrderAndPlanLengthAreChecked) {
  const IsolatorModel model(TableParams(), {"box", "cup"}, /*max_nodes=*/2);
  IsolatorState state(model);
  EXPECT_THROW(EndAction(model, 0.0, &state), std::logic_error);
  BeginAction(model, 0, "place", {}, 0.0, &state);
  EXPECT_THROW(BeginAction(model, 1, "place", {}, 0.0, &state), std::logic_error);
  EXPECT_THROW(BeginPlan(model, &state), std::logic_error);
  EndAction(model, 1.0, &state);
  EXPECT_THROW(BeginAction(model, 1, "fly", {}, 1.0, &state), std::invalid_argument);
  BeginAction(model, 1, "place", {}, 1.0, &state);
  EndAction(model, 2.0, &state);
  EXPECT_THROW(BeginAction(model, 2, "place", {}, 2.0, &state), std::length_error);
}

TEST(IsolatorRelations, ACapacityErrorLeavesTheStateUnchanged) {
  // max_nodes = 1: after "place" the gripper is full; "pick(box)" relates Vision(box)
  // (room left) and the gripper (full), so it must throw before adding any node.
  const IsolatorModel model(TableParams(), {"box", "cup"}, /*max_nodes=*/1);
  IsolatorState state(model);
  BeginAction(model, 0, "place", {}, 0.0, &state);
  EndAction(model, 1.0, &state);
  const int box[] = {0};
  EXPECT_THROW(BeginAction(model, 1, "pick", box, 1.0, &state), std::length_error);
  const int vision_box = model.InstanceIndex(FailureType::kVision, 0);
  EXPECT_TRUE(state.instances()[static_cast<std::size_t>(vision_box)].nodes.empty());
  EXPECT_FALSE(state.in_action());
  EXPECT_TRUE(state.active().empty());
}

// ---------------------------------------------------------------------------
// Replay.

TEST(Replay, StopsAtTheFirstFailureAndIsolatesInBothModes) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  Trace trace;
  trace.objects = {"box", "cup"};
  trace.events = ScenarioEvents({false, true, 5});
  // After the failure: another action and a second failure, never replayed.
  trace.events.push_back(ActionStartEvent{2, "place", {}, 2.0});
  trace.events.push_back(MakeTick(false, false, 2.1));
  trace.events.push_back(ActionEndEvent{2, ActionStatus::kFailure, 3.0, {}});

  const ReplayResult r = Replay(model, trace);
  EXPECT_TRUE(r.failure_detected);
  EXPECT_EQ(r.failed_action, 1);
  EXPECT_EQ(r.detection_time_s, 2.0);
  ASSERT_EQ(r.actions.size(), 2u);
  EXPECT_EQ(r.actions[0].status, ActionStatus::kSuccess);
  EXPECT_EQ(r.actions[1].status, ActionStatus::kFailure);
  EXPECT_EQ(r.actions[1].num_ticks, 5);
  EXPECT_EQ(r.actions[1].start_time_s, 1.0);
  EXPECT_EQ(r.actions[1].end_time_s, 2.0);
  EXPECT_THAT(r.actions[1].related, ElementsAre("Vision(box)", "Gripper(Robot)"));

  EXPECT_EQ(r.paper.mode, VerticalMode::kPaper);
  EXPECT_EQ(r.exact.mode, VerticalMode::kExact);
  // Both equal isolating the same events driven by hand, up to the failure.
  IsolatorState state(model);
  Drive(model, ScenarioEvents({false, true, 5}), &state);
  ExpectIdentical(r.paper, Isolate(model, state, VerticalMode::kPaper));
  ExpectIdentical(r.exact, Isolate(model, state, VerticalMode::kExact));
  EXPECT_THAT(Names(r.exact.candidates), ElementsAre("Gripper(Robot)"));
  ASSERT_FALSE(r.paper.beliefs.empty());
  EXPECT_EQ(r.paper.beliefs[0].name, "Gripper(Robot)");
}

TEST(Replay, TraceWithoutFailureHasNoIsolation) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  Trace trace;
  trace.objects = {"box", "cup"};
  trace.events = {PlanStartEvent{}, ActionStartEvent{0, "place", {}, 0.0}, MakeTick(true, true, 0.1),
                  ActionEndEvent{0, ActionStatus::kSuccess, 1.0, {}}};
  const ReplayResult r = Replay(model, trace);
  EXPECT_FALSE(r.failure_detected);
  EXPECT_EQ(r.failed_action, -1);
  ASSERT_EQ(r.actions.size(), 1u);
  EXPECT_EQ(r.actions[0].num_ticks, 1);
  EXPECT_TRUE(r.exact.beliefs.empty());
  EXPECT_TRUE(r.paper.beliefs.empty());
}

TEST(Replay, InconsistentTracesAreRejected) {
  const IsolatorModel model(TableParams(), {"box", "cup"});
  Trace end_without_start{{"box", "cup"}, {ActionEndEvent{0, ActionStatus::kSuccess, 1.0, {}}}};
  EXPECT_THROW(Replay(model, end_without_start), std::invalid_argument);
  Trace mismatched{{"box", "cup"},
                   {ActionStartEvent{0, "place", {}, 0.0}, ActionEndEvent{1, ActionStatus::kSuccess, 1.0, {}}}};
  EXPECT_THROW(Replay(model, mismatched), std::invalid_argument);
  Trace unknown_action{{"box", "cup"}, {ActionStartEvent{0, "fly", {}, 0.0}}};
  EXPECT_THROW(Replay(model, unknown_action), std::invalid_argument);
  Trace other_objects{{"cup", "box"}, {}};
  EXPECT_THROW(Replay(model, other_objects), std::invalid_argument);
}

// Each refusal names the event it met, so a reader of a trace file can name its line.
TEST(Replay, RefusalsNameTheirEvent) {
  const IsolatorModel model(TableParams(), {"box", "cup"}, /*max_nodes=*/1);
  const auto event_of = [&](const Trace& trace) -> std::optional<std::size_t> {
    try {
      Replay(model, trace);
    } catch (const ReplayError& e) {
      return e.event();
    }
    return std::nullopt;
  };
  const Trace plan_in_action{{"box", "cup"}, {PlanStartEvent{}, ActionStartEvent{0, "place", {}, 0.0}, PlanStartEvent{}}};
  EXPECT_EQ(event_of(plan_in_action), 2u);
  const Trace unknown_action{{"box", "cup"}, {PlanStartEvent{}, ActionStartEvent{0, "fly", {}, 0.0}}};
  EXPECT_EQ(event_of(unknown_action), 1u);
  const Trace beyond_max_nodes{{"box", "cup"},
                               {ActionStartEvent{0, "place", {}, 0.0}, ActionEndEvent{0, ActionStatus::kSuccess, 1.0, {}},
                                ActionStartEvent{1, "place", {}, 1.0}}};
  EXPECT_EQ(event_of(beyond_max_nodes), 2u);
}

}  // namespace
}  // namespace faultline::isolation
