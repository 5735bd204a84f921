#include "faultline/common/json_reader.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace faultline::common {

std::string JsonPlace::Describe(const std::string& key) const {
  std::string out = file;
  if (line > 0) out.append(":").append(std::to_string(line));  // not ":" + ...: GCC 12 -Wrestrict false positive
  out += ": ";
  if (!key.empty()) out += key + ": ";
  return out;
}

nlohmann::json ParseJson(const std::string& text, const JsonPlace& place) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(place.Describe("") + "invalid JSON at byte " + std::to_string(e.byte) +
                     ": " + e.what());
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
    throw InputError(place.Describe(key) + "integer out of range");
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
