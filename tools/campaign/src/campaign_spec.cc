#include "faultline/campaign/campaign_spec.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "faultline/common/input_error.h"
#include "faultline/isolation/params_yaml.h"
#include "faultline/learned/forest.h"
#include "faultline/isolation/strict_yaml.h"
#include "faultline/results/results_file.h"
#include "faultline/testbed/scenario_loader.h"

namespace faultline::campaign {
namespace {

using yaml::MapReader;

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;
constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr const char* kClassKeys[] = {"vision", "gripper", "localization", "external"};

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw yaml::YamlError(path + ": cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint64_t AsUint64(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) throw yaml::YamlError(yaml::Where(file, node, key) + "expected an unsigned integer");
  const std::string& s = node.Scalar();
  std::uint64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || end != s.data() + s.size() || s.empty()) {
    throw yaml::YamlError(yaml::Where(file, node, key) + "expected an unsigned 64-bit integer, got '" + s + "'");
  }
  return v;
}

// A range [lo, hi] within [min, max]; a scalar x is [x, x].
Range ReadRange(MapReader& r, const std::string& key, double min, double max, Range fallback) {
  const std::optional<YAML::Node> n = r.OptionalNode(key);
  if (!n) return fallback;
  Range out;
  if (n->IsScalar()) {
    out.lo = out.hi = yaml::AsDouble(*n, r.file(), r.Path(key));
  } else if (n->IsSequence() && n->size() == 2) {
    out.lo = yaml::AsDouble((*n)[0], r.file(), r.Path(key) + "[0]");
    out.hi = yaml::AsDouble((*n)[1], r.file(), r.Path(key) + "[1]");
  } else {
    r.FailAt(*n, key, "expected a range [lo, hi] or a number");
  }
  if (out.lo > out.hi) r.FailAt(*n, key, "range is empty: lo > hi");
  if (out.lo < min || out.hi > max) {
    std::ostringstream m;
    m << "range [" << out.lo << ", " << out.hi << "] is outside [" << min << ", " << max << "]";
    r.FailAt(*n, key, m.str());
  }
  return out;
}

double Weight(MapReader& r, const std::string& key, double fallback) {
  return r.DoubleIn(key, 0.0, 1e9, fallback);
}

// sim::ValidateFault's bounds: vision intensities and the gripper's weak factor are
// fractions; the rest (localization offsets and rates) are at most 10.
bool IsFraction(sim::FaultType type, const std::string& mode) {
  return type == sim::FaultType::kVision || mode == "weak";
}

FaultClassConfig ReadClass(MapReader r, sim::FaultType type) {
  FaultClassConfig c;
  c.type = type;
  if (!r.Has("weight")) r.Fail("weight", "missing required key 'weight'");
  c.weight = Weight(r, "weight", 0.0);
  const std::vector<std::string>& known = sim::FaultModeNames(type);
  {
    const YAML::Node modes_node = r.Node("modes");
    c.modes = r.Strings("modes");
    if (c.modes.empty()) r.FailAt(modes_node, "modes", "at least one mode is needed");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < c.modes.size(); ++i) {
      const std::string& m = c.modes[i];
      if (std::find(known.begin(), known.end(), m) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        r.FailAt(modes_node[i], "modes", "unknown " + std::string(sim::FaultTypeName(type)) + " mode '" + m +
                                             "' (expected one of: " + list + ")");
      }
      if (!seen.insert(m).second) r.FailAt(modes_node[i], "modes", "mode '" + m + "' is listed twice");
    }
  }
  if (r.Has("onset")) {
    MapReader o = r.Map("onset");
    if (o.Has("actions")) {
      const YAML::Node an = o.Node("actions");
      c.onset_actions = o.Strings("actions");
      for (std::size_t i = 0; i < c.onset_actions.size(); ++i) {
        bool ok = false;
        for (sim::ActionType t : {sim::ActionType::kMoveToObj, sim::ActionType::kPickUp, sim::ActionType::kMoveToLoc,
                                  sim::ActionType::kPutDown, sim::ActionType::kStack, sim::ActionType::kUnstack}) {
          ok = ok || c.onset_actions[i] == sim::ActionName(t);
        }
        if (!ok) o.FailAt(an[i], "actions", "unknown action '" + c.onset_actions[i] + "'");
      }
      if (c.onset_actions.empty()) o.FailAt(an, "actions", "empty list (omit the key for every action)");
    }
    c.onset_time_s = ReadRange(o, "time_s", 0.0, 3600.0, c.onset_time_s);
    o.Finish();
  } else {
    r.OptionalNode("onset");
  }
  const Range unit{1.0, 1.0};
  if (const std::optional<YAML::Node> in = r.OptionalNode("intensity"); in && in->IsMap()) {
    MapReader im(*in, r.file(), r.Path("intensity"));
    for (const std::string& m : c.modes) {
      if (!im.Has(m)) im.Fail(m, "missing intensity range of mode '" + m + "'");
      c.intensity[m] = ReadRange(im, m, 0.0, IsFraction(type, m) ? 1.0 : 10.0, unit);
    }
    im.Finish();
  } else {
    for (const std::string& m : c.modes) {
      c.intensity[m] = ReadRange(r, "intensity", 0.0, IsFraction(type, m) ? 1.0 : 10.0, unit);
    }
  }
  c.persistent_probability = r.DoubleIn("persistent", 0.0, 1.0, 1.0);
  c.duration_s = ReadRange(r, "duration_s", 0.01, 3600.0, c.duration_s);
  if (type == sim::FaultType::kLocalization) {
    c.direction_deg = ReadRange(r, "direction_deg", -360.0, 720.0, c.direction_deg);
    c.yaw_deg = ReadRange(r, "yaw_deg", -180.0, 180.0, c.yaw_deg);
  }
  if (type == sim::FaultType::kExternal) c.distance_m = ReadRange(r, "distance_m", 1e-3, 10.0, c.distance_m);  // knock needs a direction
  r.Finish();
  return c;
}

// Plan indices whose action name is allowed (all when `names` is empty).
std::vector<int> AllowedActions(const sim::Scenario& s, const std::vector<std::string>& names) {
  std::vector<int> out;
  for (std::size_t i = 0; i < s.plan.size(); ++i) {
    const std::string n = sim::ActionName(s.plan[i].type);
    if (names.empty() || std::find(names.begin(), names.end(), n) != names.end()) out.push_back(static_cast<int>(i));
  }
  return out;
}

std::vector<std::string> FeasibleModes(const FaultClassConfig& c, const sim::Scenario& s) {
  std::vector<std::string> out;
  for (const std::string& m : c.modes) {
    if (m == "misidentify" && s.world.objects.size() < 2) continue;  // needs another object's colour
    out.push_back(m);
  }
  return out;
}

sim::FaultSpec DrawFault(const FaultClassConfig& c, const sim::Scenario& s, EpisodeRng* rng) {
  const std::vector<std::string> modes = FeasibleModes(c, s);
  const std::vector<int> actions = AllowedActions(s, c.onset_actions);
  const int n_objects = static_cast<int>(s.world.objects.size());
  sim::FaultSpec f;
  f.type = c.type;
  f.mode = modes[static_cast<std::size_t>(rng->Index(static_cast<int>(modes.size())))];
  const int target = rng->Index(n_objects);
  int other = rng->Index(std::max(1, n_objects - 1));
  if (other >= target) ++other;  // skip the target itself
  f.onset.action = actions[static_cast<std::size_t>(rng->Index(static_cast<int>(actions.size())))];
  f.onset.time_s = rng->Uniform(c.onset_time_s.lo, c.onset_time_s.hi);
  const Range& in = c.intensity.at(f.mode);
  f.intensity = rng->Uniform(in.lo, in.hi);
  f.persistent = rng->Bernoulli(c.persistent_probability);
  f.duration_s = rng->Uniform(c.duration_s.lo, c.duration_s.hi);
  if (c.type == sim::FaultType::kVision || c.type == sim::FaultType::kExternal) f.target = target;
  if (f.mode == "misidentify") f.as_object = other;
  if (c.type == sim::FaultType::kLocalization) {
    f.direction_deg = rng->Uniform(c.direction_deg.lo, c.direction_deg.hi);
    f.yaw_deg = rng->Uniform(c.yaw_deg.lo, c.yaw_deg.hi);
  }
  if (c.type == sim::FaultType::kExternal) {
    const double dir_rad = rng->Uniform(0.0, 360.0) * kDegToRad;
    const double dist_m = rng->Uniform(c.distance_m.lo, c.distance_m.hi);
    f.offset_m = Eigen::Vector2d(dist_m * std::cos(dir_rad), dist_m * std::sin(dir_rad));
  }
  // The loader's checks make every draw valid; this guards the derivation itself.
  sim::ValidateFault(f, n_objects, static_cast<int>(s.plan.size()));
  return f;
}

nlohmann::json RangeJson(const Range& r) { return nlohmann::json::array({r.lo, r.hi}); }

Campaign Read(const YAML::Node& root, const std::string& file, const std::string& base_dir) {
  MapReader r(root, file);
  Campaign c;
  c.source = file;
  c.name = r.String("name");
  if (c.name.empty()) r.Fail("name", "campaign name is empty");
  c.master_seed = AsUint64(r.Node("master_seed"), file, "master_seed");
  c.episodes = r.Int("episodes");
  if (c.episodes < 1 || c.episodes > results::kMaxEpisodes) {
    r.Fail("episodes", "episodes must be in [1, " + std::to_string(results::kMaxEpisodes) + "]");
  }
  c.timeout_s = r.Double("timeout_s");
  if (!(c.timeout_s > 0.0 && c.timeout_s <= 86400.0)) r.Fail("timeout_s", "timeout_s must be in (0, 86400] s");

  const std::filesystem::path base(base_dir);
  c.params_path = r.String("params");
  c.params_resolved_path = std::filesystem::absolute(base / c.params_path).lexically_normal().string();
  c.params = isolation::LoadParamsFile(c.params_resolved_path);
  // The learned baseline beside the params (learned::ForestPathFor) is part of them: it is
  // read here so that a bad file fails the campaign before any worker starts, and its bytes
  // enter the hash so that a resume with another forest is refused.
  std::string params_bytes = ReadBytes(c.params_resolved_path);
  if (learned::LoadForestBeside(c.params_resolved_path)) {
    params_bytes += ReadBytes(learned::ForestPathFor(c.params_resolved_path));
  }
  c.params_hash = Fnv1a64Hex(params_bytes);

  if (r.Has("control")) {
    const std::string control = r.String("control");
    c.control = testbed::ParseControlMode(control);
    if (!c.control) r.Fail("control", "unknown control mode '" + control + "' (expected perceived or oracle)");
  } else {
    r.OptionalNode("control");
  }
  if (r.Has("diagnostic_look")) {
    c.diagnostic_look = r.Bool("diagnostic_look", true);
  } else {
    r.OptionalNode("diagnostic_look");
  }

  const YAML::Node list = r.Node("scenarios");
  if (!list.IsSequence() || list.size() == 0) r.FailAt(list, "scenarios", "expected a non-empty list");
  double total = 0.0;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = "scenarios[" + std::to_string(i) + "]";
    CampaignScenario cs;
    if (list[i].IsScalar()) {
      cs.path = yaml::AsString(list[i], file, key);
    } else {
      MapReader e(list[i], file, key);
      cs.path = e.String("path");
      cs.weight = Weight(e, "weight", 1.0);
      e.Finish();
    }
    cs.resolved_path = std::filesystem::absolute(base / cs.path).lexically_normal().string();
    cs.content_hash = Fnv1a64Hex(ReadBytes(cs.resolved_path));
    cs.scenario = testbed::LoadScenario(cs.resolved_path);
    if (!cs.scenario.faults.empty()) {
      throw yaml::YamlError(yaml::Where(file, list[i], key) + "scenario " + cs.path +
                            " lists its own faults; a campaign draws the faults (use faults: [])");
    }
    // Before any worker starts: a params file that cannot isolate this scenario's episodes
    // would otherwise crash every one of them.
    testbed::Scenario checked = cs.scenario;
    if (c.diagnostic_look) checked.monitor.look = *c.diagnostic_look;
    try {
      testbed::CheckParamsFitScenario(c.params, checked);
    } catch (const InputError& e) {
      throw yaml::YamlError(yaml::Where(file, list[i], key) + "params " + c.params_path + " do not fit scenario " +
                            cs.path + ": " + e.what());
    }
    total += cs.weight;
    c.scenarios.push_back(std::move(cs));
  }
  if (!(total > 0.0)) r.FailAt(list, "scenarios", "every scenario weight is 0");

  MapReader rnd = r.Map("randomisation");
  if (rnd.Has("jitter")) {
    MapReader j = rnd.Map("jitter");
    sim::JitterParams jp;
    // The scenario loader's bounds.
    jp.position_m = j.DoubleIn("position_m", 0.0, 0.2, 0.0);
    jp.yaw_rad = j.DoubleIn("yaw_deg", 0.0, 180.0, 0.0) * kDegToRad;
    j.Finish();
    c.jitter = jp;
  } else {
    rnd.OptionalNode("jitter");
  }
  c.multiple_probability = rnd.DoubleIn("multiple_probability", 0.0, 1.0, 0.0);
  MapReader fr = rnd.Map("faults");
  if (fr.Has("none")) {
    MapReader n = fr.Map("none");
    if (!n.Has("weight")) n.Fail("weight", "missing required key 'weight'");
    c.none_weight = Weight(n, "weight", 0.0);
    n.Finish();
  } else {
    fr.OptionalNode("none");
  }
  double class_total = c.none_weight;
  for (int t = 0; t < 4; ++t) {
    const auto type = static_cast<sim::FaultType>(t);
    FaultClassConfig cls;
    cls.type = type;
    if (fr.Has(kClassKeys[t])) {
      const YAML::Node node = fr.Node(kClassKeys[t]);
      cls = ReadClass(MapReader(node, file, fr.Path(kClassKeys[t])), type);
      if (cls.weight > 0.0) {
        // Every scenario that can be drawn must be able to host this class.
        for (const CampaignScenario& cs : c.scenarios) {
          if (cs.weight <= 0.0) continue;
          if (FeasibleModes(cls, cs.scenario).empty()) {
            throw yaml::YamlError(yaml::Where(file, node, fr.Path(kClassKeys[t])) + "no mode is possible in scenario " +
                                  cs.path + " (misidentify needs two objects)");
          }
          if (AllowedActions(cs.scenario, cls.onset_actions).empty()) {
            throw yaml::YamlError(yaml::Where(file, node, fr.Path(kClassKeys[t]) + ".onset.actions") +
                                  "scenario " + cs.path + " has none of these actions in its plan");
          }
        }
      }
    } else {
      fr.OptionalNode(kClassKeys[t]);
    }
    class_total += cls.weight;
    c.classes.push_back(std::move(cls));
  }
  fr.Finish();
  if (!(class_total > 0.0)) fr.Fail("none", "every fault class weight (none included) is 0");
  rnd.Finish();
  r.Finish();
  return c;
}

}  // namespace

std::uint64_t Mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

EpisodeRng::EpisodeRng(std::uint64_t master_seed, std::uint64_t k)
    : state_(Mix64(master_seed) ^ Mix64(k + kGolden)) {}

std::uint64_t SplitMix64Next(std::uint64_t* state) {
  *state += kGolden;
  return Mix64(*state);
}

std::uint64_t EpisodeRng::Next() { return SplitMix64Next(&state_); }

double EpisodeRng::Uniform01() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

double EpisodeRng::Uniform(double lo, double hi) {
  const double u = Uniform01();
  return lo == hi ? lo : lo + (hi - lo) * u;
}

int EpisodeRng::Index(int n) {
  // High 64 bits of the 128-bit product Next() * n, from 32-bit halves (n < 2^31).
  const std::uint64_t x = Next();
  const std::uint64_t m = static_cast<std::uint64_t>(n);
  const std::uint64_t lo = (x & 0xFFFFFFFFULL) * m;
  const std::uint64_t hi = (x >> 32) * m + (lo >> 32);
  return static_cast<int>(hi >> 32);
}

int EpisodeRng::Weighted(const std::vector<double>& weights) {
  double total = 0.0;
  for (double w : weights) total += w;
  const double x = Uniform01() * total;
  double sum = 0.0;
  int last_positive = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0.0) continue;
    sum += weights[i];
    last_positive = static_cast<int>(i);
    if (x < sum) return last_positive;
  }
  return last_positive;  // rounding at the top end
}

std::string Fnv1a64Hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 0x100000001b3ULL;
  }
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

Campaign LoadCampaign(const std::string& path) {
  const YAML::Node root = yaml::LoadFile(path);
  return Read(root, path, std::filesystem::absolute(path).parent_path().string());
}

Campaign LoadCampaignFromString(const std::string& text, const std::string& source_name,
                                const std::string& base_dir) {
  return Read(yaml::LoadString(text, source_name), source_name, base_dir);
}

EpisodeSpec DeriveEpisode(const Campaign& c, int k) {
  EpisodeRng rng(c.master_seed, static_cast<std::uint64_t>(k));
  EpisodeSpec spec;
  spec.index = k;
  spec.seed = rng.Next();
  std::vector<double> sw;
  for (const CampaignScenario& s : c.scenarios) sw.push_back(s.weight);
  spec.scenario = rng.Weighted(sw);
  const sim::Scenario& s = c.scenarios[static_cast<std::size_t>(spec.scenario)].scenario;
  spec.jitter = c.jitter.value_or(s.jitter);
  std::vector<double> cw = {c.none_weight};
  for (const FaultClassConfig& cls : c.classes) cw.push_back(cls.weight);
  const int cls = rng.Weighted(cw) - 1;  // -1: none
  if (cls < 0) return spec;
  spec.faults.push_back(DrawFault(c.classes[static_cast<std::size_t>(cls)], s, &rng));
  if (c.multiple_probability > 0.0 && rng.Bernoulli(c.multiple_probability)) {
    std::vector<double> other;
    for (std::size_t i = 0; i < c.classes.size(); ++i) {
      other.push_back(static_cast<int>(i) == cls ? 0.0 : c.classes[i].weight);
    }
    if (std::any_of(other.begin(), other.end(), [](double w) { return w > 0.0; })) {
      spec.faults.push_back(DrawFault(c.classes[static_cast<std::size_t>(rng.Weighted(other))], s, &rng));
    }
  }
  return spec;
}

testbed::Scenario EpisodeScenario(const Campaign& c, const EpisodeSpec& spec) {
  testbed::Scenario s = c.scenarios.at(static_cast<std::size_t>(spec.scenario)).scenario;
  s.jitter = spec.jitter;
  s.faults = spec.faults;
  if (c.control) s.control = *c.control;
  if (c.diagnostic_look) s.monitor.look = *c.diagnostic_look;
  return s;
}

nlohmann::json SpecJson(const Campaign& c, const EpisodeSpec& spec) {
  const sim::Scenario& s = c.scenarios.at(static_cast<std::size_t>(spec.scenario)).scenario;
  auto object = [&](int i) -> nlohmann::json {
    if (i < 0) return nullptr;
    return s.world.objects.at(static_cast<std::size_t>(i)).name;
  };
  nlohmann::json faults = nlohmann::json::array();
  for (const sim::FaultSpec& f : spec.faults) {
    faults.push_back({{"type", sim::FaultTypeName(f.type)},
                      {"mode", f.mode},
                      {"target", f.target >= 0 ? object(f.target) : nlohmann::json("robot")},
                      {"as", object(f.as_object)},
                      {"onset_action", f.onset.action},
                      {"onset_time_s", f.onset.time_s},
                      {"persistent", f.persistent},
                      {"duration_s", f.duration_s},
                      {"intensity", f.intensity},
                      {"direction_deg", f.direction_deg},
                      {"yaw_deg", f.yaw_deg},
                      {"offset_m", {f.offset_m.x(), f.offset_m.y()}}});
  }
  return {{"episode", spec.index},
          {"seed", spec.seed},
          {"scenario", s.name},
          {"jitter", {{"position_m", spec.jitter.position_m}, {"yaw_deg", spec.jitter.yaw_rad / kDegToRad}}},
          {"faults", faults}};
}

nlohmann::json ResolvedJson(const Campaign& c) {
  nlohmann::json scenarios = nlohmann::json::array();
  for (const CampaignScenario& s : c.scenarios) {
    scenarios.push_back({{"path", s.path},
                         {"name", s.scenario.name},
                         {"weight", s.weight},
                         {"hash", s.content_hash},
                         {"control", testbed::ControlModeName(c.control.value_or(s.scenario.control))},
                         {"diagnostic_look", c.diagnostic_look.value_or(s.scenario.monitor.look)}});
  }
  nlohmann::json classes = {{"none", {{"weight", c.none_weight}}}};
  for (const FaultClassConfig& f : c.classes) {
    nlohmann::json intensity = nlohmann::json::object();
    for (const auto& [mode, range] : f.intensity) intensity[mode] = RangeJson(range);
    nlohmann::json j = {{"weight", f.weight},
                        {"modes", f.modes},
                        {"onset", {{"actions", f.onset_actions}, {"time_s", RangeJson(f.onset_time_s)}}},
                        {"intensity", intensity},
                        {"persistent", f.persistent_probability},
                        {"duration_s", RangeJson(f.duration_s)}};
    if (f.type == sim::FaultType::kLocalization) {
      j["direction_deg"] = RangeJson(f.direction_deg);
      j["yaw_deg"] = RangeJson(f.yaw_deg);
    }
    if (f.type == sim::FaultType::kExternal) j["distance_m"] = RangeJson(f.distance_m);
    classes[sim::FaultTypeName(f.type)] = j;
  }
  nlohmann::json jitter = nullptr;
  if (c.jitter) jitter = {{"position_m", c.jitter->position_m}, {"yaw_deg", c.jitter->yaw_rad / kDegToRad}};
  return {{"name", c.name},
          {"master_seed", c.master_seed},
          {"episodes", c.episodes},
          {"timeout_s", c.timeout_s},
          {"params", {{"path", c.params_path}, {"hash", c.params_hash}}},
          {"scenarios", scenarios},
          {"randomisation", {{"jitter", jitter}, {"multiple_probability", c.multiple_probability}, {"faults", classes}}}};
}

}  // namespace faultline::campaign
