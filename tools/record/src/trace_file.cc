#include "faultline/record/trace_file.h"

#include <fstream>
#include <sstream>
#include <variant>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/common/json_reader.h"

namespace faultline::record {
namespace {

using common::JsonObject;
using common::JsonPlace;

using isolation::kNoObject;

constexpr std::size_t kMaxTraceBytes = std::size_t{256} << 20;
constexpr int kMaxRepeat = 100000;
// Marker ids index a map of at most this many markers (a bound on what a file can ask for).
constexpr int kMaxMarkerId = 9999;

class TraceParser {
 public:
  explicit TraceParser(std::string path) : path_(std::move(path)) {}

  TraceFile Parse(std::istream& in) {
    std::string line;
    int number = 0;
    std::size_t bytes = 0;
    while (std::getline(in, line)) {
      ++number;
      bytes += line.size() + 1;
      if (bytes > kMaxTraceBytes) throw InputError(path_ + ": trace larger than 256 MiB");
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      const JsonPlace place{path_, number};
      const nlohmann::json doc = ParseJson(line, place);
      JsonObject obj(doc, place);
      ParseEvent(obj);
      out_.lines.resize(out_.trace.events.size(), number);
    }
    if (!have_header_) throw InputError(path_ + ": empty trace (no episode line)");
    return std::move(out_);
  }

 private:
  void ParseEvent(JsonObject& obj) {
    const std::string event = obj.String("event");
    if (!have_header_ && event != "episode") {
      obj.Fail("event", "the first line must be the episode header, got '" + event + "'");
    }
    if (event == "episode") {
      if (have_header_) obj.Fail("event", "a second episode header");
      ParseHeader(obj);
    } else if (event == "plan") {
      out_.trace.events.push_back(isolation::PlanStartEvent{});
      plan_actions_ = 0;
    } else if (event == "action_start") {
      if (++plan_actions_ > isolation::kDefaultMaxNodes) {
        obj.Fail("event", "the plan has more than " + std::to_string(isolation::kDefaultMaxNodes) +
                              " actions (the isolator's limit, max_nodes)");
      }
      isolation::ActionStartEvent e;
      e.index = obj.Int("index");
      e.action = obj.String("action");
      e.args = obj.Strings("args");
      e.time_s = obj.Double("time_s");
      out_.trace.events.push_back(std::move(e));
    } else if (event == "tick") {
      ParseTick(obj);
    } else if (event == "action_end") {
      isolation::ActionEndEvent e;
      e.index = obj.Int("index");
      const std::string status = obj.String("status");
      if (status == "success") {
        e.status = isolation::ActionStatus::kSuccess;
      } else if (status == "failure") {
        e.status = isolation::ActionStatus::kFailure;
      } else {
        obj.Fail("status", "expected success or failure, got '" + status + "'");
      }
      e.time_s = obj.Double("time_s");
      e.check = obj.String("check", "");
      if (!e.check.empty() && e.status != isolation::ActionStatus::kFailure) {
        obj.Fail("check", "a check names what found a failure; this action succeeded");
      }
      out_.trace.events.push_back(e);
    } else {
      obj.Fail("event", "unknown event '" + event +
                            "' (expected episode, plan, action_start, tick or action_end)");
    }
    obj.Finish();
  }

  void ParseHeader(JsonObject& obj) {
    have_header_ = true;
    out_.name = obj.String("name", "");
    out_.trace.objects = obj.Strings("objects");
    if (const nlohmann::json* list_ptr = obj.Find("truth")) {
      const nlohmann::json& list = *list_ptr;
      if (!list.is_array()) obj.Fail("truth", "expected a list of injected faults");
      for (std::size_t i = 0; i < list.size(); ++i) {
        JsonObject t(list[i], obj.place(), "truth[" + std::to_string(i) + "]");
        out_.truth.push_back({t.String("type"), t.String("target", ""), t.String("note", "")});
        t.Finish();
      }
    }
  }

  int Object(JsonObject& obj, const std::string& key, bool allow_null) {
    const std::string name = allow_null ? obj.StringOrNull(key) : obj.String(key);
    if (name.empty() && allow_null) return kNoObject;
    return ObjectNamed(obj, key, name);
  }

  // The index of object `name`, read at `key` of `obj`.
  int ObjectNamed(JsonObject& obj, const std::string& key, const std::string& name) {
    for (std::size_t i = 0; i < out_.trace.objects.size(); ++i) {
      if (out_.trace.objects[i] == name) return static_cast<int>(i);
    }
    obj.Fail(key, "unknown object '" + name + "' (not in the episode's objects)");
  }

  // The indices of the objects listed at optional key `key` of `obj` (none without it).
  std::vector<int> ObjectsNamed(JsonObject& obj, const std::string& key) {
    std::vector<int> out;
    if (!obj.Has(key)) return out;
    for (const std::string& name : obj.Strings(key)) out.push_back(ObjectNamed(obj, key, name));
    return out;
  }

  // A marker's "id": an index into the map's markers.
  int MarkerId(JsonObject& obj) {
    const int id = obj.Int("id");
    if (id < 0 || id > kMaxMarkerId) obj.Fail("id", "must be in [0, " + std::to_string(kMaxMarkerId) + "]");
    return id;
  }

  Eigen::Vector3d Point(JsonObject& obj, const std::string& key) {
    const std::vector<double> p = obj.Doubles(key, 3);
    return {p[0], p[1], p[2]};
  }

  void ParseTick(JsonObject& obj) {
    const double time_s = obj.Double("time_s");
    const int repeat = obj.Int("repeat", 1);
    const double dt_s = obj.Double("dt_s", 0.1);
    if (repeat < 1 || repeat > kMaxRepeat) obj.Fail("repeat", "must be in [1, 100000]");
    if (dt_s <= 0.0) obj.Fail("dt_s", "must be > 0");
    isolation::TickEvent tick;
    JsonObject expect = obj.Object("expect");
    const nlohmann::json& expected = expect.Array("objects");
    for (std::size_t i = 0; i < expected.size(); ++i) {
      JsonObject e(expected[i], obj.place(), "expect.objects[" + std::to_string(i) + "]");
      isolation::ExpectedObject x;
      x.object = Object(e, "name", false);
      x.p_W = Point(e, "p");
      x.visible = e.Bool("visible", true);
      x.onground = e.Bool("onground", true);
      e.Finish();
      tick.expectation.objects.push_back(x);
    }
    if (const nlohmann::json* list = expect.Find("markers")) {
      if (!list->is_array()) expect.Fail("markers", "expected a list of markers");
      for (std::size_t i = 0; i < list->size(); ++i) {
        JsonObject m((*list)[i], obj.place(), "expect.markers[" + std::to_string(i) + "]");
        isolation::ExpectedMarker x;
        x.marker = MarkerId(m);
        x.p_W = Point(m, "p");
        x.visible = m.Bool("visible", true);
        m.Finish();
        tick.expectation.markers.push_back(x);
      }
    }
    tick.expectation.holding = Object(expect, "holding", true);
    if (expect.Has("presented")) {
      tick.expectation.presented = Object(expect, "presented", false);
      if (tick.expectation.presented != tick.expectation.holding) {
        expect.Fail("presented", "must be the object expected in the hand ('holding')");
      }
    }
    if (expect.Has("dropped")) {
      tick.expectation.dropped = Object(expect, "dropped", false);
      if (tick.expectation.presented != kNoObject) {
        expect.Fail("dropped", "a look presents the object in the hand ('presented') or looks for a dropped one, not both");
      }
    }
    if (expect.Has("finger_gap_m")) {
      const double gap_m = expect.Double("finger_gap_m");
      if (gap_m < 0.0) expect.Fail("finger_gap_m", "must be a non-negative distance");
      tick.expectation.finger_gap_m = gap_m;
    }
    if (expect.Has("grip_force_N")) {
      const double force_N = expect.Double("grip_force_N");
      if (!(force_N >= 0.0)) expect.Fail("grip_force_N", "must be a non-negative force");
      tick.expectation.grip_force_N = force_N;
    }
    expect.Finish();

    JsonObject observe = obj.Object("observe");
    const nlohmann::json& seen = observe.Array("objects");
    for (std::size_t i = 0; i < seen.size(); ++i) {
      JsonObject o(seen[i], obj.place(), "observe.objects[" + std::to_string(i) + "]");
      isolation::ObjectPercept x;
      x.object = Object(o, "name", false);
      x.p_W = Point(o, "p");
      x.score = o.Double("score", 1.0);
      x.clear = o.Bool("clear", true);
      x.onground = o.Bool("onground", true);
      o.Finish();
      tick.observation.objects.push_back(x);
    }
    if (const nlohmann::json* segs_ptr = observe.Find("segments")) {
      const nlohmann::json& segs = *segs_ptr;
      if (!segs.is_array()) observe.Fail("segments", "expected a list of segments");
      for (std::size_t i = 0; i < segs.size(); ++i) {
        JsonObject s(segs[i], obj.place(), "observe.segments[" + std::to_string(i) + "]");
        isolation::SegmentPercept x;
        x.p_W = Point(s, "p");
        if (s.Has("extent")) x.extent_m = Point(s, "extent");
        x.num_points = s.Int("points", 0);
        x.shaped_like = ObjectsNamed(s, "shaped_like");
        x.coloured_like = ObjectsNamed(s, "coloured_like");
        s.Finish();
        tick.observation.segments.push_back(x);
      }
    }
    if (const nlohmann::json* list = observe.Find("markers")) {
      if (!list->is_array()) observe.Fail("markers", "expected a list of markers");
      for (std::size_t i = 0; i < list->size(); ++i) {
        JsonObject m((*list)[i], obj.place(), "observe.markers[" + std::to_string(i) + "]");
        isolation::MarkerPercept x;
        x.marker = MarkerId(m);
        x.p_W = Point(m, "p");
        m.Finish();
        tick.observation.markers.push_back(x);
      }
    }
    tick.observation.handempty = observe.Bool("handempty", true);
    tick.observation.holding = Object(observe, "holding", true);
    tick.observation.grip_force_N = observe.Double("grip_force_N", 0.0);
    if (observe.Has("finger_gap_m")) {
      const double gap_m = observe.Double("finger_gap_m");
      if (gap_m < 0.0) observe.Fail("finger_gap_m", "must be a non-negative distance");
      tick.observation.finger_gap_m = gap_m;
    }
    observe.Finish();
    for (int k = 0; k < repeat; ++k) {
      tick.observation.time_s = time_s + k * dt_s;
      out_.trace.events.push_back(tick);
    }
  }

  std::string path_;
  TraceFile out_;
  bool have_header_ = false;
  int plan_actions_ = 0;  // action_start events since the last plan event
};

}  // namespace

TraceFile LoadTraceFile(const std::string& path) {
  common::CheckInputFile(path);
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  return TraceParser(path).Parse(in);
}

TraceFile ParseTrace(const std::string& text, const std::string& source_name) {
  std::istringstream in(text);
  return TraceParser(source_name).Parse(in);
}

namespace {

nlohmann::json Vec(const Eigen::Vector3d& p) { return {p.x(), p.y(), p.z()}; }

struct EventJson {
  const std::vector<std::string>& objects;

  nlohmann::json Name(int o) const {
    return o == kNoObject ? nlohmann::json(nullptr) : nlohmann::json(objects.at(static_cast<std::size_t>(o)));
  }
  nlohmann::json Names(const std::vector<int>& list) const {
    nlohmann::json out = nlohmann::json::array();
    for (const int o : list) out.push_back(Name(o));
    return out;
  }
  nlohmann::json operator()(const isolation::PlanStartEvent&) const { return {{"event", "plan"}}; }
  nlohmann::json operator()(const isolation::ActionStartEvent& e) const {
    return {{"event", "action_start"}, {"index", e.index}, {"action", e.action}, {"args", e.args},
            {"time_s", e.time_s}};
  }
  nlohmann::json operator()(const isolation::ActionEndEvent& e) const {
    nlohmann::json j = {{"event", "action_end"},
                        {"index", e.index},
                        {"status", std::string(isolation::ActionStatusKey(e.status))},
                        {"time_s", e.time_s}};
    if (!e.check.empty()) j["check"] = e.check;
    return j;
  }
  nlohmann::json operator()(const isolation::TickEvent& t) const {
    nlohmann::json expected = nlohmann::json::array();
    for (const isolation::ExpectedObject& e : t.expectation.objects) {
      expected.push_back({{"name", Name(e.object)}, {"p", Vec(e.p_W)}, {"visible", e.visible}, {"onground", e.onground}});
    }
    nlohmann::json seen = nlohmann::json::array();
    for (const isolation::ObjectPercept& o : t.observation.objects) {
      seen.push_back({{"name", Name(o.object)}, {"p", Vec(o.p_W)}, {"score", o.score}, {"clear", o.clear},
                      {"onground", o.onground}});
    }
    nlohmann::json segments = nlohmann::json::array();
    for (const isolation::SegmentPercept& s : t.observation.segments) {
      segments.push_back({{"p", Vec(s.p_W)}, {"extent", Vec(s.extent_m)}, {"points", s.num_points},
                          {"shaped_like", Names(s.shaped_like)}, {"coloured_like", Names(s.coloured_like)}});
    }
    nlohmann::json expected_markers = nlohmann::json::array();
    for (const isolation::ExpectedMarker& m : t.expectation.markers) {
      expected_markers.push_back({{"id", m.marker}, {"p", Vec(m.p_W)}, {"visible", m.visible}});
    }
    nlohmann::json markers = nlohmann::json::array();
    for (const isolation::MarkerPercept& m : t.observation.markers) {
      markers.push_back({{"id", m.marker}, {"p", Vec(m.p_W)}});
    }
    nlohmann::json observe = {{"objects", seen},
                              {"segments", segments},
                              {"markers", markers},
                              {"handempty", t.observation.handempty},
                              {"holding", Name(t.observation.holding)},
                              {"grip_force_N", t.observation.grip_force_N}};
    if (t.observation.finger_gap_m) observe["finger_gap_m"] = *t.observation.finger_gap_m;
    nlohmann::json expect = {{"objects", expected}, {"markers", expected_markers}, {"holding", Name(t.expectation.holding)}};
    if (t.expectation.finger_gap_m) expect["finger_gap_m"] = *t.expectation.finger_gap_m;
    if (t.expectation.grip_force_N) expect["grip_force_N"] = *t.expectation.grip_force_N;
    if (t.expectation.presented != kNoObject) expect["presented"] = Name(t.expectation.presented);
    if (t.expectation.dropped != kNoObject) expect["dropped"] = Name(t.expectation.dropped);
    return {{"event", "tick"}, {"time_s", t.observation.time_s}, {"expect", std::move(expect)}, {"observe", std::move(observe)}};
  }
};

}  // namespace

std::string TraceHeaderLine(const std::string& name, const std::vector<std::string>& objects) {
  return nlohmann::json{{"event", "episode"}, {"name", name}, {"objects", objects}}.dump() + "\n";
}

std::string TraceEventLine(const isolation::TraceEvent& event, const std::vector<std::string>& objects) {
  return std::visit(EventJson{objects}, event).dump() + "\n";
}

nlohmann::json ToJson(const isolation::IsolationResult& r) {
  auto belief = [](const isolation::ModelBelief& b) {
    nlohmann::json nodes = nlohmann::json::array();
    for (const auto& n : b.nodes) {
      nodes.push_back({{"action", n.action_index}, {"p_failure", n.p_failure},
                       {"label", n.labelled_failure ? "failure" : "success"}});
    }
    nlohmann::json j{{"model", b.name},
                     {"type", std::string(isolation::FailureTypeKey(b.type))},
                     {"probability", b.probability},
                     {"isolated", b.isolated},
                     {"nodes", std::move(nodes)}};
    if (b.onset_action >= 0) {
      j["onset_action"] = b.onset_action;
      j["onset_time_s"] = b.onset_time_s;
    }
    return j;
  };
  nlohmann::json candidates = nlohmann::json::array();
  for (const auto& b : r.candidates) candidates.push_back(belief(b));
  nlohmann::json beliefs = nlohmann::json::array();
  for (const auto& b : r.beliefs) beliefs.push_back(belief(b));
  return {{"threshold", r.threshold},
          {"candidates", std::move(candidates)},
          {"models", std::move(beliefs)}};
}

nlohmann::json ToJson(const isolation::ReplayResult& r) {
  nlohmann::json actions = nlohmann::json::array();
  for (const auto& a : r.actions) {
    actions.push_back({{"index", a.index},
                       {"action", a.action},
                       {"args", a.args},
                       {"status", std::string(isolation::ActionStatusKey(a.status))},
                       {"start_time_s", a.start_time_s},
                       {"end_time_s", a.end_time_s},
                       {"ticks", a.num_ticks},
                       {"related", a.related}});
  }
  nlohmann::json j{{"actions", std::move(actions)}, {"failure_detected", r.failure_detected}};
  if (r.failure_detected) {
    j["detection"] = {{"action", r.failed_action}, {"time_s", r.detection_time_s}};
    j["isolation"] = {{"paper", ToJson(r.paper)},
                      {"exact", ToJson(r.exact)},
                      {"flat", ToJson(r.flat)},
                      {"relation_only", ToJson(r.relation_only)}};
    j["isolation_at_detection"] = nullptr;
    if (r.looked) {
      j["isolation_at_detection"] = {{"paper", ToJson(r.paper_at_detection)},
                                     {"exact", ToJson(r.exact_at_detection)},
                                     {"flat", ToJson(r.flat_at_detection)},
                                     {"relation_only", ToJson(r.relation_only_at_detection)}};
    }
  }
  return j;
}

}  // namespace faultline::record
