#pragma once
/// @file
/// Strict reading of JSON objects for the tools' input files (HMM files, traces, episode
/// records, campaign.json): duplicate keys, unknown keys, missing keys and wrong types
/// throw InputError naming the file, line and key path.

#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "faultline/common/input_error.h"

namespace faultline::common {

/// Where a JSON value came from, for messages: "trace.jsonl:12: tick.observe.objects[0].p".
struct JsonPlace {
  std::string file;
  int line = 0;  ///< 0 when the whole file is one document
  std::string Describe(const std::string& key) const;
};

/// Parses `text` (one document); throws InputError with the file and line and the byte
/// offset of a syntax error, or the key path of a duplicated key (which nlohmann alone
/// would let the last one win) or of a number beyond the range of double (1e400).
nlohmann::json ParseJson(const std::string& text, const JsonPlace& place);

class JsonObject {
 public:
  /// Throws InputError unless `value` is an object.
  JsonObject(const nlohmann::json& value, JsonPlace place, std::string key_path = "");

  bool Has(const std::string& key) const;
  const nlohmann::json& Get(const std::string& key);  ///< required, any type
  /// Optional, any type: nullptr when absent or null.
  const nlohmann::json* Find(const std::string& key);
  JsonObject Object(const std::string& key);
  std::string String(const std::string& key);
  std::string String(const std::string& key, const std::string& fallback);
  double Double(const std::string& key);
  double Double(const std::string& key, double fallback);
  int Int(const std::string& key);
  int Int(const std::string& key, int fallback);
  bool Bool(const std::string& key);  ///< required
  bool Bool(const std::string& key, bool fallback);
  /// A list of finite numbers; expected_size < 0 accepts any length.
  std::vector<double> Doubles(const std::string& key, int expected_size = -1);
  std::vector<std::string> Strings(const std::string& key);
  /// Array elements (each must then be read with JsonObject or the As* helpers).
  const nlohmann::json& Array(const std::string& key);
  /// A string or null: null gives "".
  std::string StringOrNull(const std::string& key);

  /// Throws for the first key that was never asked for.
  void Finish() const;
  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  std::string Path(const std::string& key) const;
  const JsonPlace& place() const { return place_; }

 private:
  const nlohmann::json& value_;
  JsonPlace place_;
  std::string key_path_;
  std::set<std::string> known_;
};

double AsDouble(const nlohmann::json& v, const JsonPlace& place, const std::string& key);
int AsInt(const nlohmann::json& v, const JsonPlace& place, const std::string& key);
std::string AsString(const nlohmann::json& v, const JsonPlace& place, const std::string& key);

}  // namespace faultline::common
