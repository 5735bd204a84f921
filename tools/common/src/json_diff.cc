#include "faultline/common/json_diff.h"

#include <algorithm>

namespace faultline::common {
namespace {

std::string Shown(const nlohmann::json& value) {
  constexpr std::size_t kMaxChars = 80;
  std::string text = value.dump();
  if (text.size() > kMaxChars) text = text.substr(0, kMaxChars) + "...";
  return text;
}

std::string Join(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

struct Walker {
  const std::string& a_name;
  const std::string& b_name;

  std::optional<std::string> Compare(const nlohmann::json& a, const nlohmann::json& b, const std::string& path) const {
    if (a.is_object() && b.is_object()) {
      auto ia = a.begin();
      auto ib = b.begin();
      while (ia != a.end() || ib != b.end()) {
        if (ib == b.end() || (ia != a.end() && ia.key() < ib.key())) {
          return Join(path, ia.key()) + ": " + a_name + " " + Shown(*ia) + ", " + b_name + " has none";
        }
        if (ia == a.end() || ib.key() < ia.key()) {
          return Join(path, ib.key()) + ": " + a_name + " has none, " + b_name + " " + Shown(*ib);
        }
        if (auto d = Compare(*ia, *ib, Join(path, ia.key()))) return d;
        ++ia;
        ++ib;
      }
      return std::nullopt;
    }
    if (a.is_array() && b.is_array()) {
      const std::size_t n = std::min(a.size(), b.size());
      for (std::size_t i = 0; i < n; ++i) {
        if (auto d = Compare(a[i], b[i], path + "[" + std::to_string(i) + "]")) return d;
      }
      if (a.size() == b.size()) return std::nullopt;
      return path + ": " + a_name + " " + std::to_string(a.size()) + " entries, " + b_name + " " +
             std::to_string(b.size());
    }
    if (a == b) return std::nullopt;
    return (path.empty() ? std::string("(document)") : path) + ": " + a_name + " " + Shown(a) + ", " + b_name + " " +
           Shown(b);
  }
};

}  // namespace

std::optional<std::string> FirstJsonDifference(const nlohmann::json& a, const nlohmann::json& b,
                                               const std::string& a_name, const std::string& b_name) {
  return Walker{a_name, b_name}.Compare(a, b, "");
}

}  // namespace faultline::common
