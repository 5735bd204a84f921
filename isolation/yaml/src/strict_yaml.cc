#include "faultline/isolation/strict_yaml.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <system_error>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace faultline::yaml {
namespace {

// Rejects input whose nesting exceeds the limit before yaml-cpp recurses into it.
// Flow depth is the bracket depth outside quotes; block depth is bounded by the
// indentation (one level needs at least one column) plus "- " items on one line.
void CheckNesting(const std::string& text, const std::string& source, int max_depth) {
  int flow = 0;
  int line = 1;
  bool at_line_start = true;
  int indent = 0;
  int dashes = 0;
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      at_line_start = true;
      indent = 0;
      dashes = 0;
      if (quote == '\'') quote = 0;  // single-quoted scalars may span lines; keep it simple
      continue;
    }
    if (quote != 0) {
      if (c == '\\' && quote == '"') {
        ++i;
      } else if (c == quote) {
        quote = 0;
      }
      continue;
    }
    if (at_line_start) {
      if (c == ' ') {
        ++indent;
        continue;
      }
      if (c == '-' && i + 1 < text.size() && (text[i + 1] == ' ')) {
        ++dashes;
        ++indent;
        continue;
      }
      at_line_start = false;
      if (c == '#') continue;
      if (indent / 2 + dashes > 2 * max_depth) {
        throw YamlError(source + ":" + std::to_string(line) +
                        ": nesting deeper than the limit of " + std::to_string(max_depth));
      }
    }
    if (c == '#') {
      // Rest of the line is a comment when preceded by space; skip to the newline.
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
      continue;
    }
    if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      if (++flow > max_depth) {
        throw YamlError(source + ":" + std::to_string(line) +
                        ": nesting deeper than the limit of " + std::to_string(max_depth));
      }
    } else if (c == ']' || c == '}') {
      if (flow > 0) --flow;
    }
  }
}

// Levenshtein distance, for "did you mean" hints on short keys.
std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string JoinKeys(const std::set<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) {
    if (!out.empty()) out += ", ";
    out += k;
  }
  return out;
}

// "file:line:col: key: " (line and column 1-based; without them when yaml-cpp has none).
std::string WhereMark(const std::string& file, const YAML::Mark& mark, const std::string& key) {
  // A stream, not chained operator+: g++ 12 at -O3 raises a false -Wrestrict on
  // the temporaries of "a" + std::to_string(...) (GCC bug 105329).
  std::ostringstream out;
  out << file;
  if (mark.line >= 0) out << ':' << mark.line + 1 << ':' << mark.column + 1;
  out << ": ";
  if (!key.empty()) out << key << ": ";
  return out.str();
}

// Checks the keys of every mapping from the parser's events, before any node is built:
// yaml-cpp keeps the first of two equal keys without a word (`node[key]` finds it), and
// a key that is not a scalar (`? [a, b]`) has no name to look up or report. Events, not
// nodes: an alias is not walked again, however often it is used.
class KeyChecker : public YAML::EventHandler {
 public:
  explicit KeyChecker(std::string file) : file_(std::move(file)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { Node(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    Node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    frames_.push_back({false, Node(mark, nullptr), {}, {}, true, -1});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    frames_.push_back({true, Node(mark, nullptr), {}, {}, true, -1});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool map = true;
    std::string path;                 // dotted key path of this collection
    std::map<std::string, int> keys;  // maps: key -> its line (1-based)
    std::string key;                  // maps: the key whose value comes next
    bool at_key = true;               // maps: the next node is a key
    int index = -1;                   // sequences: the item being read
  };

  // A node begins at `mark` (`scalar`: its text, for a scalar); returns its key path.
  // Throws YamlError for a mapping key that is not a scalar, or one already there.
  std::string Node(const YAML::Mark& mark, const std::string* scalar) {
    if (frames_.empty()) return "";
    Frame& f = frames_.back();
    if (!f.map) return f.path + "[" + std::to_string(++f.index) + "]";
    if (f.at_key) {
      if (scalar == nullptr) {
        throw YamlError(WhereMark(file_, mark, f.path) +
                        "a mapping key must be a name (a scalar), not a list, a mapping, an alias or empty");
      }
      const std::string path = f.path.empty() ? *scalar : f.path + "." + *scalar;
      const auto [first, inserted] = f.keys.emplace(*scalar, mark.line + 1);
      if (!inserted) {
        throw YamlError(WhereMark(file_, mark, path) + "duplicate key '" + *scalar + "' (first at line " +
                        std::to_string(first->second) + ")");
      }
      f.key = *scalar;
      f.at_key = false;
      return path;
    }
    f.at_key = true;
    return f.path.empty() ? f.key : f.path + "." + f.key;
  }

  std::string file_;
  std::vector<Frame> frames_;
};

}  // namespace

YAML::Node LoadString(const std::string& text, const std::string& source_name,
                      const LoadLimits& limits) {
  if (text.size() > limits.max_bytes) {
    throw YamlError(source_name + ": file is " + std::to_string(text.size()) +
                    " bytes, more than the limit of " + std::to_string(limits.max_bytes));
  }
  CheckNesting(text, source_name, limits.max_depth);
  try {
    // The keys of the first document (the one YAML::Load reads), then the nodes.
    std::istringstream in(text);
    YAML::Parser parser(in);
    KeyChecker keys(source_name);
    parser.HandleNextDocument(keys);
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw YamlError(source_name + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
  }
}

YAML::Node LoadFile(const std::string& path, const LoadLimits& limits) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (std::filesystem::is_directory(status)) throw YamlError(path + ": is a directory, not a file");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw YamlError(path + ": not a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw YamlError(path + ": cannot open file");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size > limits.max_bytes) {
    throw YamlError(path + ": file is " + std::to_string(size) +
                    " bytes, more than the limit of " + std::to_string(limits.max_bytes));
  }
  in.seekg(0);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return LoadString(buffer.str(), path, limits);
}

std::string Where(const std::string& file, const YAML::Node& node, const std::string& key) {
  return WhereMark(file, node.Mark(), key);
}

double AsDouble(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) throw YamlError(Where(file, node, key) + "expected a number");
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    throw YamlError(Where(file, node, key) + "expected a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) {
    throw YamlError(Where(file, node, key) + "expected a finite number, got '" +
                    node.Scalar() + "'");
  }
  return value;
}

int AsInt(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) throw YamlError(Where(file, node, key) + "expected an integer");
  int value = 0;
  if (!YAML::convert<int>::decode(node, value)) {
    throw YamlError(Where(file, node, key) + "expected an integer, got '" + node.Scalar() + "'");
  }
  return value;
}

bool AsBool(const YAML::Node& node, const std::string& file, const std::string& key) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    throw YamlError(Where(file, node, key) + "expected true or false");
  }
  return value;
}

std::string AsString(const YAML::Node& node, const std::string& file, const std::string& key) {
  if (!node.IsScalar()) throw YamlError(Where(file, node, key) + "expected a string");
  return node.Scalar();
}

MapReader::MapReader(YAML::Node node, std::string file, std::string key_path)
    : node_(std::move(node)), file_(std::move(file)), key_path_(std::move(key_path)) {
  if (!node_.IsMap()) {
    throw YamlError(Where(file_, node_, key_path_) +
                    (node_.IsNull() ? "expected a mapping, got nothing" : "expected a mapping"));
  }
}

std::string MapReader::Path(const std::string& key) const {
  if (key.empty()) return key_path_;
  return key_path_.empty() ? key : key_path_ + "." + key;
}

void MapReader::Fail(const std::string& key, const std::string& message) const {
  // Point at the key itself (a map-valued entry's value starts on the next line).
  for (const auto& kv : node_) {
    if (kv.first.IsScalar() && kv.first.Scalar() == key) FailAt(kv.first, key, message);
  }
  FailAt(node_, key, message);
}

void MapReader::FailAt(const YAML::Node& node, const std::string& key,
                       const std::string& message) const {
  throw YamlError(Where(file_, node, Path(key)) + message);
}

bool MapReader::Has(const std::string& key) const {
  return node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node MapReader::Required(const std::string& key) {
  known_.insert(key);
  YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) {
    std::string hint;
    for (const auto& kv : node_) {
      const std::string other = kv.first.Scalar();
      if (other != key && EditDistance(other, key) <= 2) {
        hint = " (found '" + other + "' at line " + std::to_string(kv.first.Mark().line + 1) +
               ": a typo?)";
        break;
      }
    }
    throw YamlError(Where(file_, node_, key_path_) + "missing required key '" + key + "'" + hint);
  }
  return child;
}

YAML::Node MapReader::Node(const std::string& key) { return Required(key); }

std::optional<YAML::Node> MapReader::OptionalNode(const std::string& key) {
  known_.insert(key);
  if (!Has(key)) return std::nullopt;
  return node_[key];
}

MapReader MapReader::Map(const std::string& key) {
  return MapReader(Required(key), file_, Path(key));
}

std::string MapReader::String(const std::string& key) {
  return AsString(Required(key), file_, Path(key));
}
std::string MapReader::String(const std::string& key, const std::string& fallback) {
  auto n = OptionalNode(key);
  return n ? AsString(*n, file_, Path(key)) : fallback;
}
bool MapReader::Bool(const std::string& key, bool fallback) {
  auto n = OptionalNode(key);
  return n ? AsBool(*n, file_, Path(key)) : fallback;
}
int MapReader::Int(const std::string& key) { return AsInt(Required(key), file_, Path(key)); }
int MapReader::Int(const std::string& key, int fallback) {
  auto n = OptionalNode(key);
  return n ? AsInt(*n, file_, Path(key)) : fallback;
}
double MapReader::Double(const std::string& key) {
  return AsDouble(Required(key), file_, Path(key));
}
double MapReader::Double(const std::string& key, double fallback) {
  auto n = OptionalNode(key);
  return n ? AsDouble(*n, file_, Path(key)) : fallback;
}

namespace {
void CheckRange(const MapReader& r, const std::string& key, double v, double lo, double hi) {
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "value " << v << " is outside [" << lo << ", " << hi << "]";
    r.Fail(key, msg.str());
  }
}
}  // namespace

double MapReader::DoubleIn(const std::string& key, double lo, double hi) {
  const double v = Double(key);
  CheckRange(*this, key, v, lo, hi);
  return v;
}
double MapReader::DoubleIn(const std::string& key, double lo, double hi, double fallback) {
  const double v = Double(key, fallback);
  CheckRange(*this, key, v, lo, hi);
  return v;
}

std::vector<double> MapReader::Doubles(const std::string& key, int expected_size) {
  const YAML::Node seq = Required(key);
  if (!seq.IsSequence()) FailAt(seq, key, "expected a list of numbers");
  if (expected_size >= 0 && static_cast<int>(seq.size()) != expected_size) {
    FailAt(seq, key, "expected " + std::to_string(expected_size) + " numbers, got " +
                         std::to_string(seq.size()));
  }
  std::vector<double> out;
  out.reserve(seq.size());
  for (std::size_t i = 0; i < seq.size(); ++i) {
    out.push_back(AsDouble(seq[i], file_, Path(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<std::string> MapReader::Strings(const std::string& key) {
  const YAML::Node seq = Required(key);
  if (!seq.IsSequence()) FailAt(seq, key, "expected a list of strings");
  std::vector<std::string> out;
  out.reserve(seq.size());
  for (std::size_t i = 0; i < seq.size(); ++i) {
    out.push_back(AsString(seq[i], file_, Path(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

std::vector<std::string> MapReader::Keys() const {
  std::vector<std::string> keys;
  for (const auto& kv : node_) keys.push_back(kv.first.as<std::string>());
  return keys;
}

void MapReader::Finish() const {
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (known_.count(key) == 0) {
      throw YamlError(Where(file_, kv.first, Path(key)) + "unknown key '" + key +
                      "' (expected one of: " + JoinKeys(known_) + ")");
    }
  }
}

}  // namespace faultline::yaml
