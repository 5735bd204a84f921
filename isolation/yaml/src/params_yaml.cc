#include "faultline/isolation/params_yaml.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "faultline/isolation/strict_yaml.h"

namespace faultline::isolation {
namespace {

using faultline::yaml::MapReader;
using faultline::yaml::YamlError;

// "vision(arg1)" -> {kVision, 0}; "gripper" -> {kGripper, -1}.
Relation ParseRelation(const YAML::Node& node, const MapReader& parent, const std::string& key) {
  const std::string text = faultline::yaml::AsString(node, parent.file(), parent.Path(key));
  std::string type_key = text;
  int argument = -1;
  const auto open = text.find('(');
  if (open != std::string::npos) {
    const auto close = text.find(')', open);
    const std::string inner =
        close == std::string::npos ? "" : text.substr(open + 1, close - open - 1);
    if (close != text.size() - 1 || inner.rfind("arg", 0) != 0 || inner.size() < 4) {
      parent.FailAt(node, key, "'" + text + "' is not of the form type or type(argN)");
    }
    try {
      argument = std::stoi(inner.substr(3)) - 1;
    } catch (const std::exception&) {
      parent.FailAt(node, key, "'" + text + "' has a bad argument number");
    }
    if (argument < 0 || argument > 7) {
      parent.FailAt(node, key, "'" + text + "': argument numbers run from arg1 to arg8");
    }
    type_key = text.substr(0, open);
  }
  const auto type = ParseFailureType(type_key);
  if (!type) {
    parent.FailAt(node, key, "unknown failure model type '" + type_key +
                                 "' (expected vision, gripper, localization or external)");
  }
  if (IsPerObject(*type) && argument < 0) {
    parent.FailAt(node, key, "'" + text + "' needs an object argument, e.g. " + type_key + "(arg1)");
  }
  if (!IsPerObject(*type) && argument >= 0) {
    parent.FailAt(node, key, "'" + text + "' takes no argument");
  }
  return {*type, argument};
}

// A distribution's entries (already read from `map`) must sum to 1; the error is at the map.
void RequireSumOfOne(const MapReader& map, double sum) {
  if (std::abs(sum - 1.0) <= kProbabilitySumTolerance) return;
  std::ostringstream msg;
  msg.precision(12);
  msg << "probabilities sum to " << sum << ", not 1";
  throw YamlError(faultline::yaml::Where(map.file(), map.node(), map.Path("")) + msg.str());
}

std::vector<double> ParseCpt(MapReader cpt, FailureType type) {
  std::vector<double> p(static_cast<std::size_t>(NumSymbols(type)), 0.0);
  for (const std::string& key : cpt.Keys()) {
    const auto symbol = ParseSymbol(type, key);
    if (!symbol) {
      std::string names;
      for (int s = 0; s < NumSymbols(type); ++s) {
        names += (s ? ", " : "") + std::string(SymbolName(type, s));
      }
      cpt.Fail(key, "unknown " + std::string(FailureTypeKey(type)) + " symbol '" + key +
                        "' (expected: " + names + ")");
    }
  }
  double sum = 0.0;
  for (int s = 0; s < NumSymbols(type); ++s) {
    const std::string name(SymbolName(type, s));
    p[static_cast<std::size_t>(s)] = cpt.DoubleIn(name, 0.0, 1.0);
    sum += p[static_cast<std::size_t>(s)];
  }
  RequireSumOfOne(cpt, sum);
  cpt.Finish();
  return p;
}

// next: {success: {previous symbol: {symbol: p, ...}, ...}, failure: {...}}: one
// distribution per previous symbol, every symbol of the alphabet named; with several run
// classes, each previous symbol maps every class's lower edge to one distribution
// ({detected: {1: {...}, 4: {...}}, ...}). Rows in FailureModelParams::next_success order.
std::vector<std::vector<double>> ParseNextTable(MapReader table, FailureType type, const std::vector<int>& run_bins) {
  for (const std::string& key : table.Keys()) {
    if (!ParseSymbol(type, key)) {
      table.Fail(key, "unknown previous " + std::string(FailureTypeKey(type)) + " symbol '" + key + "'");
    }
  }
  const auto k = static_cast<std::size_t>(NumSymbols(type));
  std::vector<std::vector<double>> rows(run_bins.size() * k);
  for (std::size_t p = 0; p < k; ++p) {
    const std::string previous(SymbolName(type, static_cast<int>(p)));
    if (run_bins.size() == 1) {
      rows[p] = ParseCpt(table.Map(previous), type);
      continue;
    }
    MapReader classes = table.Map(previous);
    for (const std::string& key : classes.Keys()) {
      if (std::none_of(run_bins.begin(), run_bins.end(), [&key](int edge) { return std::to_string(edge) == key; })) {
        classes.Fail(key, "'" + key + "' is not a lower edge of run_bins");
      }
    }
    for (std::size_t r = 0; r < run_bins.size(); ++r) rows[r * k + p] = ParseCpt(classes.Map(std::to_string(run_bins[r])), type);
    classes.Finish();
  }
  table.Finish();
  return rows;
}

// detection: {success: {check: p, ...}, failure: {...}}, every check named.
std::vector<double> ParseCheckTable(MapReader table, const std::vector<std::string>& checks) {
  for (const std::string& key : table.Keys()) {
    if (std::find(checks.begin(), checks.end(), key) == checks.end()) {
      table.Fail(key, "'" + key + "' is not one of the detection_checks");
    }
  }
  std::vector<double> p;
  double sum = 0.0;
  for (const std::string& check : checks) {
    p.push_back(table.DoubleIn(check, 0.0, 1.0));
    sum += p.back();
  }
  RequireSumOfOne(table, sum);
  table.Finish();
  return p;
}

// `next` of a model or of one of its actions: required under autoregressive emissions, refused
// under independent ones.
void ParseNextTables(MapReader& m, FailureType type, EmissionModel emissions, const std::vector<int>& run_bins,
                     std::vector<std::vector<double>>* success, std::vector<std::vector<double>>* failure) {
  if (emissions == EmissionModel::kAutoregressive) {
    MapReader next = m.Map("next");
    *success = ParseNextTable(next.Map("success"), type, run_bins);
    *failure = ParseNextTable(next.Map("failure"), type, run_bins);
    next.Finish();
  } else if (m.Has("next")) {
    m.Fail("next", "next-symbol tables need `emissions: autoregressive` (the emissions are independent)");
  }
}

FailureModelParams ParseModel(MapReader m, FailureType type, EmissionModel emissions, const std::vector<int>& run_bins,
                              const std::vector<std::string>& checks,
                              const std::map<std::string, std::vector<Relation>>& relations) {
  FailureModelParams out;
  out.prior_failure = m.DoubleIn("prior", 0.0, 1.0);
  out.onset = m.DoubleIn("onset", 0.0, 1.0);
  out.recovery = m.DoubleIn("recovery", 0.0, 1.0);
  out.tick_onset = m.DoubleIn("tick_onset", 0.0, 1.0);
  if (out.tick_onset <= 0.0) m.Fail("tick_onset", "must be > 0: a fault must be able to start within an action");
  out.evidence_weight = m.DoubleIn("evidence_weight", 0.0, 1.0, out.evidence_weight);
  if (out.evidence_weight <= 0.0) m.Fail("evidence_weight", "must be > 0: every tick carries some evidence");
  MapReader cpt = m.Map("cpt");
  out.cpt_success = ParseCpt(cpt.Map("success"), type);
  out.cpt_failure = ParseCpt(cpt.Map("failure"), type);
  cpt.Finish();
  ParseNextTables(m, type, emissions, run_bins, &out.next_success, &out.next_failure);
  if (m.Has("by_action")) {
    MapReader by_action = m.Map("by_action");
    for (const std::string& action : by_action.Keys()) {
      const auto rel = relations.find(action);
      if (rel == relations.end() ||
          std::none_of(rel->second.begin(), rel->second.end(), [type](const Relation& r) { return r.type == type; })) {
        by_action.Fail(action, "the relation table does not relate " + std::string(FailureTypeKey(type)) + " to '" +
                                   action + "'");
      }
      MapReader a = by_action.Map(action);
      ActionEmissions e;
      e.evidence_weight = a.DoubleIn("evidence_weight", 0.0, 1.0);
      if (e.evidence_weight <= 0.0) a.Fail("evidence_weight", "must be > 0: every tick carries some evidence");
      MapReader action_cpt = a.Map("cpt");
      e.cpt_success = ParseCpt(action_cpt.Map("success"), type);
      e.cpt_failure = ParseCpt(action_cpt.Map("failure"), type);
      action_cpt.Finish();
      ParseNextTables(a, type, emissions, run_bins, &e.next_success, &e.next_failure);
      if (a.Has("onset")) e.onset = a.DoubleIn("onset", 0.0, 1.0);
      if (a.Has("detection")) {
        if (checks.empty()) a.Fail("detection", "detection tables need the top-level `detection_checks` list");
        MapReader detection = a.Map("detection");
        e.check_success = ParseCheckTable(detection.Map("success"), checks);
        e.check_failure = ParseCheckTable(detection.Map("failure"), checks);
        detection.Finish();
      }
      a.Finish();
      out.by_action[action] = std::move(e);
    }
    by_action.Finish();
  }
  if (!checks.empty()) {
    MapReader detection = m.Map("detection");
    out.check_success = ParseCheckTable(detection.Map("success"), checks);
    out.check_failure = ParseCheckTable(detection.Map("failure"), checks);
    detection.Finish();
  } else if (m.Has("detection")) {
    m.Fail("detection", "detection tables need the top-level `detection_checks` list");
  }
  m.Finish();
  return out;
}

IsolatorParams ParseRoot(const YAML::Node& root, const std::string& file) {
  MapReader r(root, file);
  IsolatorParams p;
  p.version = r.Int("version");
  if (p.version == 1) {
    r.Fail("version", "version 1 predates the gripper symbol closed_empty (version 2): add it to every "
                      "gripper CPT row (hand-set), or calibrate again from records of schema 9 or later");
  }
  if (p.version != kParamsVersion) {
    r.Fail("version", "unsupported version " + std::to_string(p.version) + " (this build reads " +
                          std::to_string(kParamsVersion) + ")");
  }
  const std::string mode = r.String("mode", "exact");
  if (mode == "exact") {
    p.mode = VerticalMode::kExact;
  } else if (mode == "paper") {
    p.mode = VerticalMode::kPaper;
  } else {
    r.Fail("mode", "unknown mode '" + mode + "' (expected paper or exact)");
  }
  const std::string emissions = r.String("emissions", "independent");
  if (emissions == "autoregressive") {
    p.emissions = EmissionModel::kAutoregressive;
  } else if (emissions != "independent") {
    r.Fail("emissions", "unknown emission model '" + emissions + "' (expected independent or autoregressive)");
  }
  if (auto bins = r.OptionalNode("run_bins")) {
    if (p.emissions != EmissionModel::kAutoregressive) {
      r.Fail("run_bins", "run-length classes need `emissions: autoregressive` (the emissions are independent)");
    }
    if (!bins->IsSequence() || bins->size() == 0) r.Fail("run_bins", "expected a non-empty list of run lengths [ticks]");
    p.run_bins.clear();
    for (std::size_t i = 0; i < bins->size(); ++i) {
      const std::string key = "run_bins[" + std::to_string(i) + "]";
      const int edge = faultline::yaml::AsInt((*bins)[i], file, key);
      if (edge < 1 || edge > kMaxRunClassEdge) {
        r.FailAt((*bins)[i], key, "must be from 1 to " + std::to_string(kMaxRunClassEdge) + " ticks");
      }
      if (i == 0 && edge != 1) r.FailAt((*bins)[i], key, "the first class must start at 1 tick");
      if (i > 0 && edge <= p.run_bins.back()) r.FailAt((*bins)[i], key, "must be above the class before it");
      p.run_bins.push_back(edge);
    }
  }
  p.threshold = r.DoubleIn("threshold", 0.0, 1.0);
  if (p.threshold <= 0.0) r.Fail("threshold", "must be > 0");
  p.carry_belief = r.Bool("carry_belief", true);
  if (auto checks = r.OptionalNode("detection_checks")) {
    if (!checks->IsSequence() || checks->size() == 0) {
      r.Fail("detection_checks", "expected a non-empty list of the monitor's check names");
    }
    for (std::size_t i = 0; i < checks->size(); ++i) {
      const std::string key = "detection_checks[" + std::to_string(i) + "]";
      const std::string check = faultline::yaml::AsString((*checks)[i], file, key);
      if (check.empty() || std::find(p.detection_checks.begin(), p.detection_checks.end(), check) != p.detection_checks.end()) {
        r.FailAt((*checks)[i], key, check.empty() ? "empty check name" : "'" + check + "' is listed twice");
      }
      p.detection_checks.push_back(check);
    }
  }
  if (auto f = r.OptionalNode("features")) {
    MapReader fr(*f, file, "features");
    p.features.position_tolerance_m = fr.DoubleIn("position_tolerance_m", 1e-4, 10.0, p.features.position_tolerance_m);
    p.features.shift_agreement_m = fr.DoubleIn("shift_agreement_m", 1e-4, 10.0, p.features.shift_agreement_m);
    p.features.min_grip_fraction = fr.DoubleIn("min_grip_fraction", 1e-6, 1.0, p.features.min_grip_fraction);
    p.features.min_grip_force_N = fr.DoubleIn("min_grip_force_N", 0.0, 1e4, p.features.min_grip_force_N);
    p.features.closed_gap_m = fr.DoubleIn("closed_gap_m", 0.0, 1.0, p.features.closed_gap_m);
    p.features.finger_hold_tolerance_m =
        fr.DoubleIn("finger_hold_tolerance_m", 1e-4, 1.0, p.features.finger_hold_tolerance_m);
    p.features.markers_frame = fr.Bool("markers_frame", p.features.markers_frame);
    p.features.drop_radius_m = fr.DoubleIn("drop_radius_m", 1e-4, 10.0, p.features.drop_radius_m);
    fr.Finish();
  }
  if (auto b = r.OptionalNode("baselines")) {
    MapReader br(*b, file, "baselines");
    p.flat_ticks_per_action = br.DoubleIn("flat_ticks_per_action", 1.0, 1e6, p.flat_ticks_per_action);
    br.Finish();
  }
  if (r.OptionalNode("probability_maps")) {
    MapReader mr = r.Map("probability_maps");
    for (std::string_view isolator : kMappedIsolators) {
      const std::string name(isolator);
      if (!mr.Has(name)) continue;
      ProbabilityMap* map = p.probability_maps.Find(name);
      MapReader one = mr.Map(name);
      map->slope = one.DoubleIn("slope", 0.0, 1e6);
      if (map->slope <= 0.0) one.Fail("slope", "must be > 0 (the map must keep the isolator's ranking)");
      map->intercept = one.DoubleIn("intercept", -1e6, 1e6);
      map->conditioned = one.Bool("conditioned", false);
      one.Finish();
    }
    mr.Finish();
  }
  MapReader rel = r.Map("relations");
  for (const std::string& action : rel.Keys()) {
    const YAML::Node list = rel.Node(action);
    if (!list.IsSequence()) rel.FailAt(list, action, "expected a list of failure models");
    std::vector<Relation> related;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = action + "[" + std::to_string(i) + "]";
      Relation x = ParseRelation(list[i], rel, key);
      for (const Relation& y : related) {
        if (y.type == x.type && y.argument == x.argument) rel.FailAt(list[i], key, "listed twice");
      }
      related.push_back(x);
    }
    p.relations[action] = std::move(related);
  }
  MapReader models = r.Map("models");
  for (const std::string& key : models.Keys()) {
    if (!ParseFailureType(key)) {
      models.Fail(key, "unknown failure model type '" + key +
                           "' (expected vision, gripper, localization or external)");
    }
  }
  for (FailureType t : kAllFailureTypes) {
    p.models[static_cast<std::size_t>(t)] = ParseModel(models.Map(std::string(FailureTypeKey(t))), t, p.emissions, p.run_bins, p.detection_checks,
                                                   p.relations);
  }
  models.Finish();
  r.Finish();
  try {
    ValidateParams(p);  // a second line of defence; the checks above name the line
  } catch (const std::invalid_argument& e) {
    throw YamlError(file + ": " + e.what());
  }
  return p;
}

}  // namespace

IsolatorParams LoadParamsFile(const std::string& path) {
  return ParseRoot(faultline::yaml::LoadFile(path), path);
}

IsolatorParams ParseParams(const std::string& text, const std::string& source_name) {
  return ParseRoot(faultline::yaml::LoadString(text, source_name), source_name);
}

}  // namespace faultline::isolation
