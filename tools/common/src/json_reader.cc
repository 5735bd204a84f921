#include "faultline/common/json_reader.h"

#include <cmath>
#include <functional>
#include <set>
#include <vector>

namespace faultline::common {

std::string JsonPlace::Describe(const std::string& key) const {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));  // not ":" + ...: GCC 12 -Wrestrict false positive
  out += ": ";
  if (!key.empty()) out += key + ": ";
  return out;
}

namespace {

// Where the parser is, for messages: one frame per open object or array. nlohmann keeps
// the last of two equal keys without a word, so the keys of every open object are kept
// to refuse a second one.
class KeyTracker {
 public:
  // nlohmann::json::parser_callback_t: called for every event; never filters.
  bool operator()(int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    switch (event) {
      case Event::object_start:
      case Event::array_start:
        BeginValue();
        frames_.push_back({event == Event::object_start, {}, {}, -1});
        break;
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        break;
      case Event::key: {
        Frame& f = frames_.back();
        f.key = parsed.get<std::string>();
        if (!f.keys.insert(f.key).second) throw Duplicate{Path(true), f.key};
        break;
      }
      case Event::value:
        BeginValue();
        break;
    }
    return true;
  }

  // The key path of the latest value: "observe.objects[0].p". An array's index counts
  // the elements begun; `innermost_index` false leaves out the innermost array's (a number
  // that fails to parse is not counted yet).
  std::string Path(bool innermost_index) const {
    std::string out;
    for (std::size_t i = 0; i < frames_.size(); ++i) {
      const Frame& f = frames_[i];
      if (f.object && !f.key.empty()) {
        if (!out.empty()) out += ".";
        out += f.key;
      } else if (!f.object && f.index >= 0 && (innermost_index || i + 1 < frames_.size())) {
        out.append("[").append(std::to_string(f.index)).append("]");
      }
    }
    return out;
  }

  struct Duplicate {
    std::string path;
    std::string key;
  };

 private:
  struct Frame {
    bool object = true;
    std::set<std::string> keys;  // objects: the keys seen so far
    std::string key;             // objects: the key being read
    int index = -1;              // arrays: the element being read
  };

  void BeginValue() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().index;
  }

  std::vector<Frame> frames_;
};

}  // namespace

nlohmann::json ParseJson(const std::string& text, const JsonPlace& place) {
  KeyTracker tracker;
  try {
    return nlohmann::json::parse(text, std::ref(tracker));
  } catch (const KeyTracker::Duplicate& d) {
    throw InputError(place.Describe(d.path) + "duplicate key '" + d.key + "'");
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(place.Describe("") + "invalid JSON at byte " + std::to_string(e.byte) +
                     ": " + e.what());
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond the range of double (1e400).
    throw InputError(place.Describe(tracker.Path(false)) + "number out of range: " + e.what());
  }
}

double AsDouble(const nlohmann::json& v, const JsonPlace& place, const std::string& key) {
  if (!v.is_number()) throw InputError(place.Describe(key) + "expected a number, got " + v.dump());
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(place.Describe(key) + "expected a finite number");
  return d;
}

int AsInt(const nlohmann::json& v, const JsonPlace& place, const std::string& key) {
  if (!v.is_number_integer()) {
    throw InputError(place.Describe(key) + "expected an integer, got " + v.dump());
  }
  const auto i = v.get<long long>();
  if (i < -2147483647LL || i > 2147483647LL) {
    throw InputError(place.Describe(key) + "integer " + v.dump() + " is out of range");
  }
  return static_cast<int>(i);
}

std::string AsString(const nlohmann::json& v, const JsonPlace& place, const std::string& key) {
  if (!v.is_string()) throw InputError(place.Describe(key) + "expected a string, got " + v.dump());
  return v.get<std::string>();
}

JsonObject::JsonObject(const nlohmann::json& value, JsonPlace place, std::string key_path)
    : value_(value), place_(std::move(place)), key_path_(std::move(key_path)) {
  if (!value_.is_object()) {
    throw InputError(place_.Describe(key_path_) + "expected a JSON object, got " + value_.dump());
  }
}

std::string JsonObject::Path(const std::string& key) const {
  return key_path_.empty() ? key : key_path_ + "." + key;
}

void JsonObject::Fail(const std::string& key, const std::string& message) const {
  throw InputError(place_.Describe(Path(key)) + message);
}

bool JsonObject::Has(const std::string& key) const {
  return value_.contains(key) && !value_.at(key).is_null();
}

const nlohmann::json& JsonObject::Get(const std::string& key) {
  known_.insert(key);
  if (!value_.contains(key)) {
    throw InputError(place_.Describe(key_path_) + "missing required key '" + key + "'");
  }
  return value_.at(key);
}

const nlohmann::json* JsonObject::Find(const std::string& key) {
  known_.insert(key);
  return Has(key) ? &value_.at(key) : nullptr;
}

JsonObject JsonObject::Object(const std::string& key) {
  return JsonObject(Get(key), place_, Path(key));
}

std::string JsonObject::String(const std::string& key) { return AsString(Get(key), place_, Path(key)); }
std::string JsonObject::String(const std::string& key, const std::string& fallback) {
  known_.insert(key);
  return Has(key) ? AsString(value_.at(key), place_, Path(key)) : fallback;
}
double JsonObject::Double(const std::string& key) { return AsDouble(Get(key), place_, Path(key)); }
double JsonObject::Double(const std::string& key, double fallback) {
  known_.insert(key);
  return Has(key) ? AsDouble(value_.at(key), place_, Path(key)) : fallback;
}
int JsonObject::Int(const std::string& key) { return AsInt(Get(key), place_, Path(key)); }
int JsonObject::Int(const std::string& key, int fallback) {
  known_.insert(key);
  return Has(key) ? AsInt(value_.at(key), place_, Path(key)) : fallback;
}
bool JsonObject::Bool(const std::string& key) {
  const nlohmann::json& v = Get(key);
  if (!v.is_boolean()) Fail(key, "expected true or false, got " + v.dump());
  return v.get<bool>();
}
bool JsonObject::Bool(const std::string& key, bool fallback) {
  known_.insert(key);
  if (!Has(key)) return fallback;
  const nlohmann::json& v = value_.at(key);
  if (!v.is_boolean()) Fail(key, "expected true or false, got " + v.dump());
  return v.get<bool>();
}

std::vector<double> JsonObject::Doubles(const std::string& key, int expected_size) {
  const nlohmann::json& v = Array(key);
  if (expected_size >= 0 && static_cast<int>(v.size()) != expected_size) {
    Fail(key, "expected " + std::to_string(expected_size) + " numbers, got " + std::to_string(v.size()));
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(AsDouble(v[i], place_, Path(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<std::string> JsonObject::Strings(const std::string& key) {
  const nlohmann::json& v = Array(key);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(AsString(v[i], place_, Path(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

const nlohmann::json& JsonObject::Array(const std::string& key) {
  const nlohmann::json& v = Get(key);
  if (!v.is_array()) Fail(key, "expected a list, got " + v.dump());
  return v;
}

std::string JsonObject::StringOrNull(const std::string& key) {
  known_.insert(key);
  if (!Has(key)) return "";
  return AsString(value_.at(key), place_, Path(key));
}

void JsonObject::Finish() const {
  for (const auto& item : value_.items()) {
    if (known_.count(item.key()) == 0) {
      std::string expected;
      for (const auto& k : known_) expected += (expected.empty() ? "" : ", ") + k;
      throw InputError(place_.Describe(Path(item.key())) + "unknown key '" + item.key() +
                       "' (expected one of: " + expected + ")");
    }
  }
}

}  // namespace faultline::common
