#pragma once
/// @file
/// features_i: what each failure model looks at in one tick. Every function maps
/// an Observation (predicates) plus the executor's Expectation to one discrete
/// symbol of a small alphabet; the model's CPTs give P(symbol | success) and
/// P(symbol | failure). All functions are noexcept and allocate nothing.

#include <array>
#include <optional>
#include <string_view>

#include "faultline/isolation/observation.h"

namespace faultline::isolation {

/// The failure hypotheses of Altan & Sariel-Talay 2014 (DESIGN.md section 4).
enum class FailureType : int { kVision = 0, kGripper = 1, kLocalization = 2, kExternal = 3 };
inline constexpr int kNumFailureTypes = 4;
inline constexpr std::array<FailureType, kNumFailureTypes> kAllFailureTypes = {
    FailureType::kVision, FailureType::kGripper, FailureType::kLocalization,
    FailureType::kExternal};

/// "vision", "gripper", "localization", "external" (the parameter-file keys).
std::string_view FailureTypeKey(FailureType type);
/// "Vision", "Gripper", "Localization", "ExternalEvent" (the paper's model names).
std::string_view FailureTypeLabel(FailureType type);
std::optional<FailureType> ParseFailureType(std::string_view key);
/// True for models with one instance per object (Vision(o)); false for robot- or
/// world-level models (one instance each).
bool IsPerObject(FailureType type);

/// Vision(o): what the camera shows where o should be.
enum VisionSymbol : int {
  kVisionUnobserved = 0,  ///< o not expected in view (or held): no evidence
  kVisionDetected,        ///< object(o) detected within tolerance of its expected position
                          ///< (in the markers' frame: FeatureParams::markers_frame)
  kVisionDisplaced,       ///< object(o) detected, but away from its expected position
  kVisionUnrecognised,    ///< no object(o), but a segment or another object is where o should be,
                          ///< or a segment shaped like o (SegmentPercept::shaped_like) anywhere
                          ///< in view that no other missing object is nearer to
  kVisionMissing,         ///< nothing at all where o should be, nor a segment shaped like o
  kNumVisionSymbols
};

/// Gripper(Robot): the pressure pads and the finger encoders against what the hand should
/// hold. An empty hand where o should be is told apart by where the fingers are: closed to
/// their stop, they met nothing (o was not between them: moved away, or never where the hand
/// went); anywhere else, they did not close or let go (no_close, drop). With nothing expected
/// in the hand, the encoders are checked against the opening the fingers were commanded to
/// hold: fingers that leave it have lost their motor's force (a real hand's motor fault).
enum GripperSymbol : int {
  kGripperIdle = 0,     ///< nothing expected in the hand, the fingers where commanded (or no
                        ///< opening to hold): no evidence
  kGripperHolding,      ///< holding(o) as expected with a normal grip force
  kGripperWeak,         ///< holding(o) as expected but the grip force is below normal
  kGripperEmpty,        ///< handempty (or another object) while o should be held, the fingers
                        ///< not closed shut (or their gap not reported)
  kGripperClosedEmpty,  ///< handempty while o should be held, the fingers closed shut
  kGripperOffCommand,   ///< nothing expected in the hand, the fingers more than
                        ///< finger_hold_tolerance_m off the opening they are held at and had
                        ///< reached (Expectation::finger_gap_m)
  kNumGripperSymbols
};

/// Localization(Robot): do the references seen (the detected objects expected in view and
/// the map's markers expected in view and seen) agree with the believed pose?
enum LocalizationSymbol : int {
  kLocalizationNoReference = 0,  ///< no reference seen: no evidence
  kLocalizationConsistent,       ///< every reference seen is where it should be
  kLocalizationCommonShift,      ///< every reference seen is displaced, by one rigid motion of
                                 ///< the plane when several (a shift and a turn)
  kLocalizationPartialShift,     ///< some displaced, some not, or offsets disagree
  kNumLocalizationSymbols
};

/// ExternalEvent: has the world changed in a way the robot did not cause?
enum ExternalSymbol : int {
  kExternalNoReference = 0,  ///< no object expected in view: no evidence
  kExternalAsExpected,       ///< every expected object is (at least as a segment) in place
                             ///< (in the markers' frame: FeatureParams::markers_frame)
  kExternalDisplaced,        ///< an object moved or toppled while others stayed in place
  kExternalGone,             ///< nothing at all where an expected object should be
  kExternalAllShifted,       ///< every reference seen (two at least, objects and markers)
                             ///< displaced by one rigid motion of the plane (points to
                             ///< localization)
  kNumExternalSymbols
};

/// Number of symbols of a model type's alphabet.
int NumSymbols(FailureType type);
/// Symbol names, as used for CPT keys in the parameter file.
std::string_view SymbolName(FailureType type, int symbol);
std::optional<int> ParseSymbol(FailureType type, std::string_view name);

/// Thresholds the feature functions use; filled from the parameter file.
struct FeatureParams {
  /// A detection farther than this from its expected position is displaced [m].
  /// Default: 5 cm, five times the 1 cm segmentation accuracy.
  double position_tolerance_m = 0.05;
  /// Displaced references agree (a common shift) when one rigid motion of the plane takes
  /// every reference seen to within this of where it is seen [m].
  double shift_agreement_m = 0.04;
  /// While holding, pads pressing less than this fraction of the force the grasp commands
  /// (Expectation::grip_force_N) are a weak grip. Default: 0.5, the monitor's own grip
  /// check's lower bound (testbed::MonitorParams::min_grip_fraction); fault-free the pads
  /// stay within 2% of the command while carrying. [-]
  double min_grip_fraction = 0.5;
  /// Without the commanded force (a trace without it): a grip force below this is weak [N].
  double min_grip_force_N = 2.0;
  /// A gap between the finger pads below this is closed shut [m]. Default: 1 cm, above the
  /// encoders' and the pads' compliance (millimetres) and below any object the robot grasps
  /// (the bundled ones are 5 cm wide).
  double closed_gap_m = 0.01;
  /// Open fingers further than this from the opening they are held at have left it (and
  /// within it they have reached it) [m]. Default: 2.5 cm, half the narrowest bundled object:
  /// fault-free, the held fingers drift up to about 1 cm shut while the arm moves (the
  /// opening force is small); fingers whose motor lost its force close by 8 cm.
  double finger_hold_tolerance_m = 0.025;
  /// Judge Vision(o) and ExternalEvent where the map's markers in view put an object: when at
  /// least two markers are seen, one displaced beyond position_tolerance_m and all within
  /// shift_agreement_m of one rigid motion of the plane, each object is expected where that
  /// motion takes its believed position. Markers lie fixed on the floor, so their common
  /// motion is the perceived world's offset under a localization error: an object only the
  /// error displaced is then detected in place, and one an external event moved or vision
  /// lost stands out from it. false: the believed positions themselves.
  bool markers_frame = true;
  /// A dropped object (Expectation::dropped) comes to rest within this planar distance of
  /// where it lands [m]. Default: on seven seeds of the bundled gripper_weak_transport it
  /// rested 0.03 to 0.17 m from there (a box bounces and tumbles).
  double drop_radius_m = 0.25;
};

int VisionFeature(int object, const Observation& obs, const Expectation& expect,
                  const FeatureParams& params) noexcept;
int GripperFeature(const Observation& obs, const Expectation& expect,
                   const FeatureParams& params) noexcept;
int LocalizationFeature(const Observation& obs, const Expectation& expect,
                        const FeatureParams& params) noexcept;
int ExternalFeature(const Observation& obs, const Expectation& expect,
                    const FeatureParams& params) noexcept;

/// Dispatches on the model type (object is ignored for robot-level models).
int ComputeFeature(FailureType type, int object, const Observation& obs,
                   const Expectation& expect, const FeatureParams& params) noexcept;

}  // namespace faultline::isolation
