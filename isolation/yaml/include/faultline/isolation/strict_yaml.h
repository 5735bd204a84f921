#pragma once
/// @file
/// Strict YAML reading shared by every faultline loader (isolation parameters,
/// scenarios, campaigns). Unknown keys, wrong types and impossible values become a
/// YamlError whose message names the file, line, column and dotted key path:
///   "params.yaml:12:5: models.vision.cpt.success: probabilities sum to 0.9, not 1"
/// Input size and nesting depth are bounded before yaml-cpp sees the text, since
/// yaml-cpp recurses once per nesting level and deep input overflows the stack. Every
/// mapping's keys must be distinct scalars: yaml-cpp alone keeps the first of two equal
/// keys and cannot name a key `? [a, b]`.

#include <cstddef>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace faultline::yaml {

class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LoadLimits {
  std::size_t max_bytes = std::size_t{4} << 20;  ///< 4 MiB
  int max_depth = 64;                             ///< nested maps/sequences
};

/// Reads and parses `path`. Throws YamlError naming the file when it is missing, a
/// directory or not a regular file, on I/O errors and limit violations, and naming the
/// line and column too for syntax errors, duplicate keys and keys that are not scalars.
YAML::Node LoadFile(const std::string& path, const LoadLimits& limits = {});

/// Parses text that came from `source_name` (used in messages); same checks.
YAML::Node LoadString(const std::string& text, const std::string& source_name,
                      const LoadLimits& limits = {});

/// Message prefix "file:line:col: key: " for a node (line and column 1-based).
std::string Where(const std::string& file, const YAML::Node& node, const std::string& key);

/// Reads one YAML mapping, remembering which keys were consumed so that Finish()
/// can reject the rest as unknown. All accessors throw YamlError on a missing key,
/// a wrong type or (for the checked variants) an out-of-range value.
class MapReader {
 public:
  /// `key_path` is the dotted path of `node` from the document root ("" at root).
  MapReader(YAML::Node node, std::string file, std::string key_path = "");

  bool Has(const std::string& key) const;
  YAML::Node Node(const std::string& key);                  ///< required, any type
  std::optional<YAML::Node> OptionalNode(const std::string& key);
  MapReader Map(const std::string& key);                    ///< required nested map

  std::string String(const std::string& key);
  std::string String(const std::string& key, const std::string& fallback);
  bool Bool(const std::string& key, bool fallback);
  int Int(const std::string& key);
  int Int(const std::string& key, int fallback);
  double Double(const std::string& key);
  double Double(const std::string& key, double fallback);
  /// Finite double in [lo, hi].
  double DoubleIn(const std::string& key, double lo, double hi);
  double DoubleIn(const std::string& key, double lo, double hi, double fallback);
  /// Sequence of finite doubles; `expected_size` < 0 accepts any length.
  std::vector<double> Doubles(const std::string& key, int expected_size = -1);
  std::vector<std::string> Strings(const std::string& key);

  /// Keys of the mapping, in document order.
  std::vector<std::string> Keys() const;
  /// Throws for the first key never read ("unknown key 'x' (expected one of: ...)").
  void Finish() const;

  [[noreturn]] void Fail(const std::string& key, const std::string& message) const;
  [[noreturn]] void FailAt(const YAML::Node& node, const std::string& key,
                           const std::string& message) const;

  const std::string& file() const { return file_; }
  std::string Path(const std::string& key) const;
  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node Required(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string key_path_;
  std::set<std::string> known_;  // every key the caller asked about
};

/// Converts a scalar node, throwing YamlError (file, line, key) on a type mismatch.
double AsDouble(const YAML::Node& node, const std::string& file, const std::string& key);
int AsInt(const YAML::Node& node, const std::string& file, const std::string& key);
bool AsBool(const YAML::Node& node, const std::string& file, const std::string& key);
std::string AsString(const YAML::Node& node, const std::string& file, const std::string& key);

}  // namespace faultline::yaml
