#include "faultline/record/episode_record.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/common/json_reader.h"

namespace faultline::record {
namespace {

using common::JsonObject;
using common::JsonPlace;
using nlohmann::json;

const std::set<std::string> kStatuses = {kSucceeded, kFailed, kInvalid, kCrashed, kTimeout};
const std::set<std::string> kFaultTypes = {"vision", "gripper", "localization", "external"};

json Nullable(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json Nullable(const std::optional<int>& v) { return v ? json(*v) : json(nullptr); }

std::string Item(const std::string& key, std::size_t i) { return key + "[" + std::to_string(i) + "]"; }

// A required JSON integer that fits `long`.
long Long(JsonObject& obj, const std::string& key) {
  const json& v = obj.Get(key);
  if (!v.is_number_integer()) obj.Fail(key, "expected an integer, got " + v.dump());
  return v.get<long>();
}

std::optional<double> OptionalDouble(JsonObject& obj, const std::string& key) {
  const json* v = obj.Find(key);
  if (v == nullptr) return std::nullopt;
  return common::AsDouble(*v, obj.place(), obj.Path(key));
}

std::string FaultType(JsonObject& obj, const std::string& key) {
  const std::string type = obj.String(key);
  if (kFaultTypes.count(type) == 0) {
    obj.Fail(key, "unknown type '" + type + "' (vision | gripper | localization | external)");
  }
  return type;
}

// The first action that ran at or after the fault's onset action and failed by the
// ground truth, if the fault started (the rule FillConsequences documents).
std::optional<int> FirstConsequence(const FaultTruth& fault, const std::vector<ActionOutcome>& actions) {
  if (!fault.started) return std::nullopt;
  for (std::size_t i = static_cast<std::size_t>(std::max(fault.onset_action, 0)); i < actions.size(); ++i) {
    if (actions[i].ran && actions[i].truth == "failure") return static_cast<int>(i);
  }
  return std::nullopt;
}

// Schema 4's consequence fields, checked against the record's actions (read first).
void ReadConsequence(JsonObject& f, const std::vector<ActionOutcome>& actions, FaultTruth* out) {
  out->consequence = f.Bool("consequence");
  f.Get("consequence_action");  // required, null without a consequence
  if (const json* v = f.Find("consequence_action")) {
    const int index = common::AsInt(*v, f.place(), f.Path("consequence_action"));
    if (index < 0 || static_cast<std::size_t>(index) >= actions.size()) {
      f.Fail("consequence_action", std::to_string(index) + " is not an action index (the record has " +
                                       std::to_string(actions.size()) + " actions)");
    }
    out->consequence_action = index;
  }
  if (out->consequence != out->consequence_action.has_value()) {
    f.Fail("consequence_action", out->consequence ? "null although consequence is true"
                                                  : "set although consequence is false");
  }
  const std::optional<int> derived = FirstConsequence(*out, actions);
  if (derived != out->consequence_action) {
    const std::string why =
        !out->started ? std::string("the fault never started, so it has none")
                      : "the first action at or after onset action " + std::to_string(out->onset_action) +
                            " that ran and failed by the ground truth is " +
                            (derived ? "action " + std::to_string(*derived) : std::string("none"));
    // Both name a consequence but not the same action: the index is wrong; else the flag is.
    f.Fail(out->consequence && derived ? "consequence_action" : "consequence",
           "disagrees with the record's actions: " + why);
  }
}

FaultTruth ReadFault(JsonObject& f, int schema, const std::vector<ActionOutcome>& actions) {
  FaultTruth out;
  out.type = FaultType(f, "type");
  out.target = f.String("target");
  out.mode = f.String("mode");
  out.onset_action = f.Int("onset_action");
  out.onset_time_s = f.Double("onset_time_s");
  out.persistent = f.Bool("persistent");
  out.duration_s = f.Double("duration_s");
  out.intensity = f.Double("intensity");
  out.started = f.Bool("started");
  f.Get("start_s");  // required; null only in schema-1 records of episodes that never started
  out.start_s = OptionalDouble(f, "start_s").value_or(0.0);
  if (schema >= 2 && f.Find("start_s") == nullptr) f.Fail("start_s", "expected a number, got null");
  out.manifested = f.Bool("manifested");
  if (schema >= 8) {
    f.Get("manifested_s");  // required, null when not manifested
    out.manifested_s = OptionalDouble(f, "manifested_s");
    if (out.manifested_s && !out.manifested) f.Fail("manifested_s", "set, but the fault did not manifest");
    if (out.manifested_s && *out.manifested_s < out.start_s) {
      f.Fail("manifested_s", "before the fault started (start_s " + std::to_string(out.start_s) + ")");
    }
  }
  if (schema == 1) {
    // Planned-fault details that schema-1 crashed/timeout records carried.
    for (const char* key : {"as", "direction_deg", "yaw_deg", "offset_m"}) f.Find(key);
  }
  if (schema >= 4) ReadConsequence(f, actions, &out);  // earlier schemas: FillConsequences
  f.Finish();
  return out;
}

Candidate ReadCandidate(JsonObject& c, int schema) {
  Candidate out;
  out.model = c.String("model");
  out.type = FaultType(c, "type");
  out.target = c.String("target");
  const auto probability = [&c](const char* key) {
    const double p = c.Double(key);
    if (p < -1e-9 || p > 1.0 + 1e-9) c.Fail(key, "not in [0, 1]: " + std::to_string(p));
    return p;
  };
  out.probability = probability("probability");
  out.calibrated = schema >= 12 ? probability("calibrated") : out.probability;
  c.Get("onset_action");
  if (const json* onset = c.Find("onset_action")) out.onset_action = common::AsInt(*onset, c.place(), c.Path("onset_action"));
  c.Finish();
  return out;
}

// Every isolator's list of `obj` into `out`.
void ReadIsolators(JsonObject& obj, int schema, std::map<std::string, std::vector<Candidate>>* out) {
  std::vector<std::string> names = kIsolatorNames;
  if (schema >= 6 && obj.Has(kForestIsolator)) names.push_back(kForestIsolator);  // optional
  for (const std::string& name : names) {
    const json& list = obj.Array(name);
    std::vector<Candidate>& candidates = (*out)[name];
    for (std::size_t i = 0; i < list.size(); ++i) {
      JsonObject c(list[i], obj.place(), obj.Path(Item(name, i)));
      candidates.push_back(ReadCandidate(c, schema));
    }
  }
}

Isolation ReadIsolation(JsonObject& iso, int schema) {
  Isolation out;
  out.threshold = iso.Double("threshold");
  ReadIsolators(iso, schema, &out.isolators);
  if (schema >= 5) {
    iso.Get("at_detection");  // required, null without a look
    if (iso.Has("at_detection")) {
      JsonObject at = iso.Object("at_detection");
      ReadIsolators(at, schema, &out.at_detection);
      at.Finish();
    }
  }
  iso.Finish();
  return out;
}

ActionOutcome ReadAction(JsonObject& a) {
  ActionOutcome out;
  out.action = a.String("action");
  out.status = a.String("status");
  out.truth = a.String("truth");
  out.ran = a.Has("start_s");
  if (out.ran) {
    out.start_s = a.Double("start_s");
    out.end_s = a.Double("end_s");
    out.reason = a.String("reason");
  }
  a.Finish();
  return out;
}

ObjectPose ReadPose(JsonObject& o) {
  ObjectPose out;
  out.name = o.String("name");
  const std::vector<double> p = o.Doubles("p_W", 3);
  const std::vector<double> q = o.Doubles("q_WO", 4);
  std::copy(p.begin(), p.end(), out.p_W.begin());
  std::copy(q.begin(), q.end(), out.q_WO.begin());
  o.Finish();
  return out;
}

ActionFeatures ReadFeatures(JsonObject& f) {
  ActionFeatures out;
  out.action_index = f.Int("action_index");
  out.times_s = f.Doubles("times");
  const json& models = f.Get("models");
  if (!models.is_object()) f.Fail("models", "expected an object of model -> symbols, got " + models.dump());
  for (const auto& [name, symbols] : models.items()) {
    if (!symbols.is_string()) f.Fail("models." + name, "expected a string of symbol digits");
    const std::string s = symbols.get<std::string>();
    if (s.size() != out.times_s.size()) {
      f.Fail("models." + name, std::to_string(s.size()) + " symbols for " + std::to_string(out.times_s.size()) +
                                   " ticks");
    }
    for (char ch : s) {
      if (ch < '0' || ch > '9') f.Fail("models." + name, std::string("symbol '") + ch + "' is not a digit");
    }
    out.models[name] = s;
  }
  f.Finish();
  return out;
}

// A required number >= 0 (a time).
double NonNegative(JsonObject& obj, const std::string& key) {
  const double v = obj.Double(key);
  if (!(v >= 0.0)) obj.Fail(key, "must be >= 0, got " + std::to_string(v));
  return v;
}

ProfileStage ReadProfileStage(JsonObject& s) {
  ProfileStage out{s.String("stage"), NonNegative(s, "wall_s"), NonNegative(s, "cpu_s"), Long(s, "calls")};
  if (out.calls < 0) s.Fail("calls", "must be >= 0");
  s.Finish();
  return out;
}

template <typename T, typename Read>
std::vector<T> ReadList(JsonObject& obj, const std::string& key, Read read) {
  const json& list = obj.Array(key);
  std::vector<T> out;
  out.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) {
    JsonObject item(list[i], obj.place(), obj.Path(Item(key, i)));
    out.push_back(read(item));
  }
  return out;
}

}  // namespace

json ToJson(const EpisodeRecord& r) {
  json faults = json::array();
  for (const FaultTruth& f : r.faults) {
    faults.push_back({{"type", f.type}, {"target", f.target}, {"mode", f.mode}, {"onset_action", f.onset_action},
                      {"onset_time_s", f.onset_time_s}, {"persistent", f.persistent}, {"duration_s", f.duration_s},
                      {"intensity", f.intensity}, {"started", f.started}, {"start_s", f.start_s},
                      {"manifested", f.manifested}, {"manifested_s", Nullable(f.manifested_s)},
                      {"consequence", f.consequence},
                      {"consequence_action", Nullable(f.consequence_action)}});
  }
  json actions = json::array();
  for (const ActionOutcome& a : r.actions) {
    json j = {{"action", a.action}, {"status", a.status}, {"truth", a.truth}};
    if (a.ran) {
      j["start_s"] = a.start_s;
      j["end_s"] = a.end_s;
      j["reason"] = a.reason;
    }
    actions.push_back(std::move(j));
  }
  json detection = nullptr;
  if (r.detection) {
    detection = {{"action_index", r.detection->action_index}, {"action", r.detection->action},
                 {"time_s", r.detection->time_s}, {"reason", r.detection->reason}, {"check", r.detection->check},
                 {"object", r.detection->object.empty() ? json(nullptr) : json(r.detection->object)}};
  }
  json isolation = nullptr;
  if (r.isolation) {
    auto lists = [](const std::map<std::string, std::vector<Candidate>>& isolators, json* out) {
      for (const auto& [name, candidates] : isolators) {
        json list = json::array();
        for (const Candidate& c : candidates) {
          list.push_back({{"model", c.model}, {"type", c.type}, {"target", c.target}, {"probability", c.probability},
                          {"calibrated", c.calibrated}, {"onset_action", Nullable(c.onset_action)}});
        }
        (*out)[name] = std::move(list);
      }
    };
    isolation = {{"threshold", r.isolation->threshold}};
    lists(r.isolation->isolators, &isolation);
    json at_detection = nullptr;
    if (!r.isolation->at_detection.empty()) lists(r.isolation->at_detection, &at_detection);
    isolation["at_detection"] = std::move(at_detection);
  }
  json objects = json::array();
  for (const ObjectPose& o : r.objects) objects.push_back({{"name", o.name}, {"p_W", o.p_W}, {"q_WO", o.q_WO}});
  json features = json::array();
  for (const ActionFeatures& f : r.features) {
    features.push_back({{"action_index", f.action_index}, {"times", f.times_s}, {"models", f.models}});
  }
  json j = {{"schema", kEpisodeSchema},  // the layout written here, whatever schema r was read from
            {"version", r.version},
            {"scenario", r.scenario},
            {"source", r.source},
            {"control", r.control},
            {"episode", r.episode},
            {"seed", r.seed},
            {"status", r.status},
            {"invalid_reason", r.invalid_reason},
            {"faults", std::move(faults)},
            {"actions", std::move(actions)},
            {"detection", std::move(detection)},
            {"isolation", std::move(isolation)},
            {"latency", {{"onset_to_detection_s", Nullable(r.onset_to_detection_s)}}},
            {"objects", std::move(objects)},
            {"features", std::move(features)},
            {"sim_time_s", r.sim_time_s},
            {"wall_time_s", r.wall_time_s},
            {"ticks", r.ticks}};
  if (r.worker) {
    j["worker"] = {{"pid", r.worker->pid}, {"episode_in_worker", r.worker->episode_in_worker},
                   {"rss_kb", r.worker->rss_kb}};
  }
  if (r.profile) {
    json stages = json::array();
    for (const ProfileStage& s : r.profile->stages) {
      stages.push_back({{"stage", s.stage}, {"wall_s", s.wall_s}, {"cpu_s", s.cpu_s}, {"calls", s.calls}});
    }
    j["profile"] = {{"wall_s", r.profile->wall_s}, {"cpu_s", r.profile->cpu_s}, {"stages", std::move(stages)}};
  }
  return j;
}

void RequireCurrentFeatures(const EpisodeRecord& record, const std::string& where) {
  if (record.schema >= kFeatureAlphabetSchema || record.features.empty()) return;
  throw InputError(where + ": schema " + std::to_string(record.schema) + " features predate the gripper symbol " +
                   "closed_empty (schema " + std::to_string(kFeatureAlphabetSchema) + "): their 'empty' mixes " +
                   "fingers closed on nothing with fingers that did not close; run the campaign again with this " +
                   "faultline to calibrate or re-isolate from it");
}

EpisodeRecord FromJson(const json& j, const std::string& where) {
  JsonObject obj(j, JsonPlace{where, 0});
  EpisodeRecord r;
  r.schema = obj.Int("schema", 1);
  if (r.schema < 1) obj.Fail("schema", "must be >= 1");
  if (r.schema > kEpisodeSchema) {
    obj.Fail("schema", "record schema " + std::to_string(r.schema) + " is newer than this faultline reads (" +
                           std::to_string(kEpisodeSchema) + "); use the faultline version that wrote it");
  }
  r.version = obj.String("version");
  r.scenario = obj.String("scenario");
  r.source = obj.String("source");
  if (r.schema >= 3) {
    r.control = obj.String("control");
    if (r.control != "perceived" && r.control != "oracle") {
      obj.Fail("control", "unknown control mode '" + r.control + "' (perceived | oracle)");
    }
  } else {
    r.control = "oracle";  // before closed-loop control, the controllers were handed the truth
  }
  r.episode = obj.Int("episode");
  const json& seed = obj.Get("seed");
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0)) {
    obj.Fail("seed", "expected a non-negative integer, got " + seed.dump());
  }
  r.seed = seed.get<std::uint64_t>();
  r.status = obj.String("status");
  if (kStatuses.count(r.status) == 0) {
    obj.Fail("status", "unknown status '" + r.status + "' (succeeded | failed | invalid | crashed | timeout)");
  }
  r.invalid_reason = obj.String("invalid_reason");
  const int schema = r.schema;
  // Actions first: schema 4's fault consequences are checked against them.
  r.actions = ReadList<ActionOutcome>(obj, "actions", ReadAction);
  const std::vector<ActionOutcome>& actions = r.actions;
  r.faults = ReadList<FaultTruth>(obj, "faults",
                                  [schema, &actions](JsonObject& f) { return ReadFault(f, schema, actions); });
  if (schema < 4) FillConsequences(&r);
  obj.Get("detection");
  if (obj.Has("detection")) {
    JsonObject d = obj.Object("detection");
    r.detection = Detection{d.Int("action_index"), d.String("action"), d.Double("time_s"), d.String("reason"),
                            schema < 4 ? std::string("effect") : d.String("check"),
                            schema >= 13 ? d.StringOrNull("object") : std::string()};
    if (!(r.detection->check == "effect" || r.detection->check == "held" || r.detection->check == "grip" ||
          r.detection->check == "still" || r.detection->check == "seen" || r.detection->check == "pose")) {
      d.Fail("check", "expected effect, held, grip, still, seen or pose, got '" + r.detection->check + "'");
    }
    d.Finish();
  }
  obj.Get("isolation");
  if (obj.Has("isolation")) {
    JsonObject iso = obj.Object("isolation");
    r.isolation = ReadIsolation(iso, schema);
  }
  if (r.detection && !r.isolation) obj.Fail("isolation", "missing or null although a failure was detected");
  obj.Get("latency");
  if (obj.Has("latency")) {
    JsonObject latency = obj.Object("latency");
    r.onset_to_detection_s = OptionalDouble(latency, "onset_to_detection_s");
    if (schema == 1) latency.Find("onset_to_isolation_s");  // schema 1: a copy of the above
    latency.Finish();
  }
  r.objects = ReadList<ObjectPose>(obj, "objects", ReadPose);
  r.features = ReadList<ActionFeatures>(obj, "features", ReadFeatures);
  r.sim_time_s = obj.Double("sim_time_s");
  r.wall_time_s = obj.Double("wall_time_s");
  r.ticks = obj.Int("ticks");
  if (obj.Has("worker")) {
    JsonObject w = obj.Object("worker");
    r.worker = WorkerInfo{Long(w, "pid"), w.Int("episode_in_worker"), Long(w, "rss_kb")};
    w.Finish();
  } else {
    obj.Find("worker");
  }
  if (schema >= 7 && obj.Has("profile")) {
    JsonObject p = obj.Object("profile");
    r.profile = EpisodeProfile{NonNegative(p, "wall_s"), NonNegative(p, "cpu_s"),
                               ReadList<ProfileStage>(p, "stages", ReadProfileStage)};
    p.Finish();
  } else if (schema >= 7) {
    obj.Find("profile");
  }
  obj.Finish();
  return r;
}

void FillConsequences(EpisodeRecord* record) {
  for (FaultTruth& f : record->faults) {
    f.consequence_action = FirstConsequence(f, record->actions);
    f.consequence = f.consequence_action.has_value();
  }
}

EpisodeRecord ParseRecordLine(const std::string& line, const std::string& where) {
  return FromJson(common::ParseJson(line, JsonPlace{where, 0}), where);
}

std::vector<EpisodeRecord> ReadRecordsFile(const std::string& path, std::vector<int>* lines) {
  common::CheckInputFile(path);
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the episode records");
  std::vector<EpisodeRecord> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    out.push_back(ParseRecordLine(line, path + ":" + std::to_string(line_no)));
    if (lines != nullptr) lines->push_back(line_no);
  }
  return out;
}

std::vector<std::string> RecordInputFiles(const std::vector<std::string>& inputs) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  for (const std::string& in : inputs) {
    const fs::path p(in);
    if (fs::is_directory(p)) {
      std::vector<std::string> found;
      for (const auto& e : fs::directory_iterator(p)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("episodes", 0) == 0 && e.path().extension() == ".jsonl") found.push_back(e.path().string());
      }
      if (found.empty()) throw InputError(in + ": no episodes*.jsonl in this folder");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(p)) {
      files.push_back(in);
    } else {
      throw InputError(in + ": no such file or folder");
    }
  }
  return files;
}

std::string FaultModelName(const std::string& type, const std::string& target) {
  if (type == "vision") return "Vision(" + target + ")";
  if (type == "gripper") return "Gripper(Robot)";
  if (type == "localization") return "Localization(Robot)";
  if (type == "external") return "ExternalEvent";
  throw std::invalid_argument("unknown fault type '" + type + "'");
}

std::optional<isolation::FailureType> ModelFailureType(const std::string& model) {
  for (isolation::FailureType type : isolation::kAllFailureTypes) {
    const std::string label(isolation::FailureTypeLabel(type));
    if (model == label || model.rfind(label + "(", 0) == 0) return type;
  }
  return std::nullopt;
}

}  // namespace faultline::record
