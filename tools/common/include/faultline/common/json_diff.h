#pragma once
/// @file
/// Where two JSON documents first differ, for messages that name a field.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace faultline::common {

/// The first place where `a` and `b` differ, walking objects by key in sorted order
/// (nlohmann::json's order) and arrays by index, as
/// "isolation.exact[0].probability: <a_name> 0.71, <b_name> 0.69" (values longer than 80
/// characters cut, a key missing on one side said so); nullopt when they are equal.
/// Numbers compare exactly (1 and 1.0 are equal).
std::optional<std::string> FirstJsonDifference(const nlohmann::json& a, const nlohmann::json& b,
                                               const std::string& a_name, const std::string& b_name);

}  // namespace faultline::common
