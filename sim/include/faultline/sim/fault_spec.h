#pragma once
/// @file
/// A fault to inject, as the scenario file states it (see faults.h for what each
/// type and mode does). Plain data, part of sim::Scenario.

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace faultline::sim {

enum class FaultType { kVision, kGripper, kLocalization, kExternal };
const char* FaultTypeName(FaultType type);  ///< "vision", "gripper", ...

struct FaultOnset {
  int action = 0;       ///< plan index
  double time_s = 0.0;  ///< after that action's start
};

struct FaultSpec {
  FaultType type = FaultType::kVision;
  std::string mode;        ///< see the file comment; validated by ValidateFault
  int target = -1;         ///< object index for vision and external, else -1
  int as_object = -1;      ///< vision misidentify: the object whose colour o takes
  FaultOnset onset;
  bool persistent = true;
  double duration_s = 1.0; ///< when not persistent
  double intensity = 1.0;
  double direction_deg = 0.0;               ///< localization bias/jump/drift direction
  double yaw_deg = 0.0;                     ///< localization jump yaw error
  /// External move/remove: displacement in W [m]; knock: its direction (length unused).
  Eigen::Vector2d offset_m = Eigen::Vector2d(0.3, 0.0);
};

/// What ValidateFault throws: the offending field by its scenario key ("intensity",
/// "onset.action", ...) and the problem, so a loader can point at the key's line.
class FaultSpecError : public std::invalid_argument {
 public:
  FaultSpecError(std::string field, std::string message);
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

 private:
  std::string field_;
  std::string message_;
};

/// Throws FaultSpecError naming the field if `fault` is not meaningful for a
/// scenario with `num_objects` objects and `plan_size` actions. Only the fields the
/// mode uses are range-checked (a campaign fills the others with draws that the mode
/// ignores); every number must be finite.
void ValidateFault(const FaultSpec& fault, int num_objects, int plan_size);

/// The modes of a fault type, the default first ("degrade", "weak", "bias", "move").
const std::vector<std::string>& FaultModeNames(FaultType type);

}  // namespace faultline::sim
