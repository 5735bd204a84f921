#include "faultline/sim/fault_spec.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace faultline::sim {
namespace {

// Value ranges of the modes' intensities: a fraction for vision and the gripper, metres
// (bias, jump) or metres per second (drift) for localization. 10 m is far beyond any
// indoor odometry error; the same bounds as the campaign's draws.
constexpr double kMaxLocalization = 10.0;
constexpr double kMaxOffset_m = 10.0;

const std::vector<std::string> kModes[] = {
    {"degrade", "misidentify", "flicker"},
    {"weak", "no_close", "drop"},
    {"bias", "jump", "drift"},
    {"move", "remove", "knock"},
};

bool Finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

}  // namespace

FaultSpecError::FaultSpecError(std::string field, std::string message)
    : std::invalid_argument(field + ": " + message), field_(std::move(field)), message_(std::move(message)) {}

const char* FaultTypeName(FaultType type) {
  switch (type) {
    case FaultType::kVision: return "vision";
    case FaultType::kGripper: return "gripper";
    case FaultType::kLocalization: return "localization";
    case FaultType::kExternal: return "external";
  }
  return "?";
}

const std::vector<std::string>& FaultModeNames(FaultType type) { return kModes[static_cast<int>(type)]; }

void ValidateFault(const FaultSpec& f, int num_objects, int plan_size) {
  const std::vector<std::string>& modes = FaultModeNames(f.type);
  if (std::find(modes.begin(), modes.end(), f.mode) == modes.end()) {
    std::string expected;
    for (const std::string& m : modes) expected += (expected.empty() ? "" : ", ") + m;
    throw FaultSpecError("mode", "unknown " + std::string(FaultTypeName(f.type)) + " mode '" + f.mode +
                                     "' (expected " + expected + ")");
  }
  const bool on_object = f.type == FaultType::kVision || f.type == FaultType::kExternal;
  if (on_object && (f.target < 0 || f.target >= num_objects)) {
    throw FaultSpecError("target", std::string("a ") + FaultTypeName(f.type) + " fault needs a target object");
  }
  if (!on_object && f.target != -1) {
    throw FaultSpecError("target",
                         std::string("a ") + FaultTypeName(f.type) + " fault acts on the robot, not on an object");
  }
  if (f.mode == "misidentify") {
    if (f.as_object < 0 || f.as_object >= num_objects) {
      throw FaultSpecError("as", "misidentify needs the object whose colour the target takes");
    }
    if (f.as_object == f.target) throw FaultSpecError("as", "an object cannot be misidentified as itself");
  } else if (f.as_object != -1) {
    throw FaultSpecError("as", "only vision misidentify takes an 'as' object");
  }
  if (f.onset.action < 0 || f.onset.action >= plan_size) {
    throw FaultSpecError("onset.action", "onset action " + std::to_string(f.onset.action) + " is not in the plan of " +
                                             std::to_string(plan_size) + " actions");
  }
  if (!(std::isfinite(f.onset.time_s) && f.onset.time_s >= 0.0)) {
    throw FaultSpecError("onset.time_s", "onset time must be finite and >= 0 s");
  }
  if (!(std::isfinite(f.duration_s) && f.duration_s > 0.0)) {
    throw FaultSpecError("duration_s", "duration must be finite and > 0 s");
  }
  for (const auto& [name, value] : {std::pair<const char*, double>{"intensity", f.intensity},
                                    {"direction_deg", f.direction_deg},
                                    {"yaw_deg", f.yaw_deg}}) {
    if (!std::isfinite(value)) throw FaultSpecError(name, "must be finite");
  }
  if (!Finite(f.offset_m)) throw FaultSpecError("offset", "must be finite");
  const bool fraction = f.type == FaultType::kVision || f.mode == "weak";
  if (fraction && !(f.intensity >= 0.0 && f.intensity <= 1.0)) {
    throw FaultSpecError("intensity", f.mode + " intensity must be in [0, 1]");
  }
  if (f.type == FaultType::kLocalization) {
    if (!(f.intensity >= 0.0 && f.intensity <= kMaxLocalization)) {
      throw FaultSpecError("intensity", f.mode + (f.mode == "drift" ? " rate must be in [0, 10] m/s"
                                                                    : " offset must be in [0, 10] m"));
    }
    if (f.mode == "jump" && std::abs(f.yaw_deg) > 180.0) {
      throw FaultSpecError("yaw_deg", "jump yaw error must be in [-180, 180] deg");
    }
  }
  if (f.type == FaultType::kExternal) {
    const double length = f.offset_m.norm();
    if (!(length > 0.0 && length <= kMaxOffset_m)) {
      throw FaultSpecError("offset", f.mode + (f.mode == "knock" ? " needs a direction: offset must be non-zero"
                                                                 : " offset length must be in (0, 10] m"));
    }
  }
}

}  // namespace faultline::sim
