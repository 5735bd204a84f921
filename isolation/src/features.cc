#include "faultline/isolation/features.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

namespace faultline::isolation {
namespace {

constexpr std::array<std::string_view, kNumVisionSymbols> kVisionNames = {
    "unobserved", "detected", "displaced", "unrecognised", "missing"};
constexpr std::array<std::string_view, kNumGripperSymbols> kGripperNames = {
    "idle", "holding", "weak", "empty", "closed_empty", "off_command"};
constexpr std::array<std::string_view, kNumLocalizationSymbols> kLocalizationNames = {
    "no_reference", "consistent", "common_shift", "partial_shift"};
constexpr std::array<std::string_view, kNumExternalSymbols> kExternalNames = {
    "no_reference", "as_expected", "displaced", "gone", "all_shifted"};

template <std::size_t N>
std::optional<int> FindName(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

const ExpectedObject* FindExpected(const Expectation& expect, int object) noexcept {
  for (const ExpectedObject& e : expect.objects) {
    if (e.object == object) return &e;
  }
  return nullptr;
}

// The highest-scoring detection of `object` (several can occur with clutter).
const ObjectPercept* FindDetection(const Observation& obs, int object) noexcept {
  const ObjectPercept* best = nullptr;
  for (const ObjectPercept& p : obs.objects) {
    if (p.object == object && (best == nullptr || p.score > best->score)) best = &p;
  }
  return best;
}

// An object of the world the camera should see: expected in view and not in the hand (the
// one the hand presents included) nor fallen from it: Vision(o) alone judges those.
bool InView(const ExpectedObject& e, const Expectation& expect) noexcept {
  return e.visible && e.object != expect.holding && e.object != expect.dropped;
}

// Something other than object(o) where o should be: an unmatched segment, or a
// detection of another object (misidentification).
bool SomethingElseNear(const Observation& obs, int object, const Eigen::Vector3d& p_W,
                       double tolerance_m) noexcept {
  for (const SegmentPercept& s : obs.segments) {
    if ((s.p_W - p_W).norm() <= tolerance_m) return true;
  }
  for (const ObjectPercept& p : obs.objects) {
    if (p.object != object && (p.p_W - p_W).norm() <= tolerance_m) return true;
  }
  return false;
}

const MarkerPercept* FindMarker(const Observation& obs, int marker) noexcept {
  for (const MarkerPercept& m : obs.markers) {
    if (m.marker == marker) return &m;
  }
  return nullptr;
}

// Planar displacements of the detected references: the in-view objects and the map's markers
// expected in view and seen. A localization error moves and turns the whole perceived world
// by one rigid motion of the plane (the believed pose composed with the inverse of the true
// one); an external event moves one object and no marker.
struct ShiftStats {
  int detected = 0;    // references seen
  int displaced = 0;   // of those, farther than the tolerance (planar)
  bool agree = true;   // every reference within shift_agreement of one rigid motion's image
};

// Calls f(expected, seen) with the planar positions of each reference seen.
template <typename F>
void ForEachReference(const Observation& obs, const Expectation& expect, F&& f) {
  for (const ExpectedObject& e : expect.objects) {
    if (!InView(e, expect)) continue;
    if (const ObjectPercept* d = FindDetection(obs, e.object)) f(e.p_W.head<2>(), d->p_W.head<2>());
  }
  for (const ExpectedMarker& e : expect.markers) {
    const MarkerPercept* d = e.visible ? FindMarker(obs, e.marker) : nullptr;
    if (d != nullptr) f(e.p_W.head<2>(), d->p_W.head<2>());
  }
}

// A rigid motion of the plane: p -> R p + t on the horizontal coordinates.
struct PlaneMotion {
  Eigen::Rotation2Dd R{0.0};
  Eigen::Vector2d t = Eigen::Vector2d::Zero();

  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const { return R * p + t; }
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const {
    const Eigen::Vector2d q = (*this)(Eigen::Vector2d(p.head<2>()));
    return {q.x(), q.y(), p.z()};
  }
};

// The least-squares rigid motion taking the expected positions to the seen ones (2-D Kabsch:
// the rotation from the centred cross terms, then the translation of the centroids) over the
// pairs each(f) calls f(expected, seen) with (at least one).
template <typename Each>
PlaneMotion FitMotion(Each&& each) {
  int n = 0;
  Eigen::Vector2d sum_expected = Eigen::Vector2d::Zero();
  Eigen::Vector2d sum_seen = Eigen::Vector2d::Zero();
  each([&](const Eigen::Vector2d& e, const Eigen::Vector2d& o) {
    ++n;
    sum_expected += e;
    sum_seen += o;
  });
  const Eigen::Vector2d c_expected = sum_expected / n;
  const Eigen::Vector2d c_seen = sum_seen / n;
  double dot = 0.0, cross = 0.0;
  each([&](const Eigen::Vector2d& e, const Eigen::Vector2d& o) {
    const Eigen::Vector2d a = e - c_expected, b = o - c_seen;
    dot += a.dot(b);
    cross += a.x() * b.y() - a.y() * b.x();
  });
  PlaneMotion m;
  m.R = Eigen::Rotation2Dd(std::atan2(cross, dot));
  m.t = c_seen - m.R * c_expected;
  return m;
}

ShiftStats ComputeShift(const Observation& obs, const Expectation& expect,
                        const FeatureParams& params) noexcept {
  ShiftStats stats;
  const auto each = [&](auto&& f) { ForEachReference(obs, expect, f); };
  each([&](const Eigen::Vector2d& e, const Eigen::Vector2d& o) {
    ++stats.detected;
    if ((o - e).norm() > params.position_tolerance_m) ++stats.displaced;
  });
  if (stats.displaced < 2) return stats;
  const PlaneMotion m = FitMotion(each);
  each([&](const Eigen::Vector2d& e, const Eigen::Vector2d& o) {
    if ((m(e) - o).norm() > params.shift_agreement_m) stats.agree = false;
  });
  return stats;
}

// Where the perceived world puts what the executor expects at a place: the markers' rigid
// motion, when the map's markers expected in view and seen fix one (FeatureParams::
// markers_frame; at least two seen, one of them displaced beyond position_tolerance, every
// one within shift_agreement of the fit), else the identity. A localization error moves the
// whole perceived world by one rigid motion (the believed pose composed with the inverse of
// the true one); the markers are fixed to the floor, so no external event moves them: under
// their motion, an object the error alone displaced is where it should be seen.
PlaneMotion SeenFrame(const Observation& obs, const Expectation& expect, const FeatureParams& params) noexcept {
  if (!params.markers_frame) return {};
  const auto each = [&](auto&& f) {
    for (const ExpectedMarker& e : expect.markers) {
      const MarkerPercept* d = e.visible ? FindMarker(obs, e.marker) : nullptr;
      if (d != nullptr) f(e.p_W.head<2>(), d->p_W.head<2>());
    }
  };
  int seen = 0, displaced = 0;
  each([&](const Eigen::Vector2d& e, const Eigen::Vector2d& o) {
    ++seen;
    if ((o - e).norm() > params.position_tolerance_m) ++displaced;
  });
  if (seen < 2 || displaced == 0) return {};
  const PlaneMotion m = FitMotion(each);
  bool agree = true;
  each([&](const Eigen::Vector2d& e, const Eigen::Vector2d& o) {
    if ((m(e) - o).norm() > params.shift_agreement_m) agree = false;
  });
  return agree ? m : PlaneMotion{};
}

// A segment shaped like `object` (SegmentPercept::shaped_like) anywhere in view, which no
// other object explains better: every other object it is shaped like that is expected in
// view and not detected is farther from it than `where`, o's expected place (all in the
// frame `frame` maps the believed positions into). Depth keeps an object's shape whatever
// its colour looks like, and it keeps it wherever the object went.
bool ShapedSegmentFor(const Observation& obs, const Expectation& expect, const PlaneMotion& frame,
                      int object, const Eigen::Vector3d& where) noexcept {
  for (const SegmentPercept& s : obs.segments) {
    if (std::find(s.shaped_like.begin(), s.shaped_like.end(), object) == s.shaped_like.end()) continue;
    const double distance_m = (s.p_W - where).norm();
    bool nearest = true;
    for (const int other : s.shaped_like) {
      if (other == object) continue;
      const ExpectedObject* e = FindExpected(expect, other);
      if (e == nullptr || !InView(*e, expect) || FindDetection(obs, other) != nullptr) continue;
      if ((s.p_W - frame(e->p_W)).norm() < distance_m) nearest = false;
    }
    if (nearest) return true;
  }
  return false;
}

// Vision(o) of an object judged where `near` says (a predicate of a position), by template or
// colour alike: detected when o is detected there or a segment there is coloured like o;
// unrecognised when only something else (a segment, another object) is there; missing when
// nothing is.
template <typename Near>
int ByTemplateOrColour(int object, const Observation& obs, Near&& near) noexcept {
  for (const ObjectPercept& p : obs.objects) {
    if (p.object == object && near(p.p_W)) return kVisionDetected;
  }
  bool something = false;
  for (const SegmentPercept& s : obs.segments) {
    if (!near(s.p_W)) continue;
    if (std::find(s.coloured_like.begin(), s.coloured_like.end(), object) != s.coloured_like.end()) {
      return kVisionDetected;
    }
    something = true;
  }
  for (const ObjectPercept& p : obs.objects) something = something || (p.object != object && near(p.p_W));
  return something ? kVisionUnrecognised : kVisionMissing;
}

// Vision(o) of the object the hand presents (Expectation::presented), `e` where the
// executor believes the hand holds it. It moves with the robot, so the markers' frame does
// not apply; the pads cut its height and outline, so the template's match is rare and its
// shape says nothing, but its colour is o's (ByTemplateOrColour within position_tolerance_m).
// Unobserved once the pads no longer hold it (it fell: the hand has nothing to judge the
// camera by).
int InHandVisionFeature(int object, const ExpectedObject& e, const Observation& obs,
                        const FeatureParams& params) noexcept {
  if (!e.visible || obs.holding != object) return kVisionUnobserved;
  return ByTemplateOrColour(object, obs, [&](const Eigen::Vector3d& p_W) {
    return (p_W - e.p_W).norm() <= params.position_tolerance_m;
  });
}

// Vision(o) of the object the pads lost (Expectation::dropped), `e` on the floor where it
// lands. It may have bounced or tumbled, so it is looked for within drop_radius_m (planar) of
// there, relative to the robot (no markers' frame), by colour as well as by template (a
// tumbled box can fail the template's height gate): ByTemplateOrColour.
int DroppedVisionFeature(int object, const ExpectedObject& e, const Observation& obs,
                         const FeatureParams& params) noexcept {
  if (!e.visible) return kVisionUnobserved;
  return ByTemplateOrColour(object, obs, [&](const Eigen::Vector3d& p_W) {
    return (p_W - e.p_W).head<2>().norm() <= params.drop_radius_m;
  });
}

}  // namespace

std::string_view FailureTypeKey(FailureType type) {
  switch (type) {
    case FailureType::kVision: return "vision";
    case FailureType::kGripper: return "gripper";
    case FailureType::kLocalization: return "localization";
    case FailureType::kExternal: return "external";
  }
  return "?";
}

std::string_view FailureTypeLabel(FailureType type) {
  switch (type) {
    case FailureType::kVision: return "Vision";
    case FailureType::kGripper: return "Gripper";
    case FailureType::kLocalization: return "Localization";
    case FailureType::kExternal: return "ExternalEvent";
  }
  return "?";
}

std::optional<FailureType> ParseFailureType(std::string_view key) {
  for (FailureType t : kAllFailureTypes) {
    if (FailureTypeKey(t) == key) return t;
  }
  return std::nullopt;
}

bool IsPerObject(FailureType type) { return type == FailureType::kVision; }

int NumSymbols(FailureType type) {
  switch (type) {
    case FailureType::kVision: return kNumVisionSymbols;
    case FailureType::kGripper: return kNumGripperSymbols;
    case FailureType::kLocalization: return kNumLocalizationSymbols;
    case FailureType::kExternal: return kNumExternalSymbols;
  }
  return 0;
}

std::string_view SymbolName(FailureType type, int symbol) {
  if (symbol < 0 || symbol >= NumSymbols(type)) return "?";
  const auto i = static_cast<std::size_t>(symbol);
  switch (type) {
    case FailureType::kVision: return kVisionNames[i];
    case FailureType::kGripper: return kGripperNames[i];
    case FailureType::kLocalization: return kLocalizationNames[i];
    case FailureType::kExternal: return kExternalNames[i];
  }
  return "?";
}

std::optional<int> ParseSymbol(FailureType type, std::string_view name) {
  switch (type) {
    case FailureType::kVision: return FindName(kVisionNames, name);
    case FailureType::kGripper: return FindName(kGripperNames, name);
    case FailureType::kLocalization: return FindName(kLocalizationNames, name);
    case FailureType::kExternal: return FindName(kExternalNames, name);
  }
  return std::nullopt;
}

int VisionFeature(int object, const Observation& obs, const Expectation& expect,
                  const FeatureParams& params) noexcept {
  const ExpectedObject* e = FindExpected(expect, object);
  if (e != nullptr && object == expect.presented) return InHandVisionFeature(object, *e, obs, params);
  if (e != nullptr && object == expect.dropped) return DroppedVisionFeature(object, *e, obs, params);
  if (e == nullptr || !InView(*e, expect)) return kVisionUnobserved;
  const PlaneMotion frame = SeenFrame(obs, expect, params);
  const Eigen::Vector3d where = frame(e->p_W);
  if (const ObjectPercept* d = FindDetection(obs, object)) {
    return (d->p_W - where).norm() <= params.position_tolerance_m ? kVisionDetected : kVisionDisplaced;
  }
  return SomethingElseNear(obs, object, where, params.position_tolerance_m) ||
                 ShapedSegmentFor(obs, expect, frame, object, where)
             ? kVisionUnrecognised
             : kVisionMissing;
}

int GripperFeature(const Observation& obs, const Expectation& expect,
                   const FeatureParams& params) noexcept {
  if (expect.holding == kNoObject) {
    const bool off = expect.finger_gap_m && obs.finger_gap_m &&
                     std::abs(*obs.finger_gap_m - *expect.finger_gap_m) > params.finger_hold_tolerance_m;
    return off ? kGripperOffCommand : kGripperIdle;
  }
  if (obs.handempty) {
    return obs.finger_gap_m && *obs.finger_gap_m < params.closed_gap_m ? kGripperClosedEmpty : kGripperEmpty;
  }
  if (obs.holding != expect.holding) return kGripperEmpty;
  const double min_N = expect.grip_force_N ? params.min_grip_fraction * *expect.grip_force_N : params.min_grip_force_N;
  return obs.grip_force_N >= min_N ? kGripperHolding : kGripperWeak;
}

int LocalizationFeature(const Observation& obs, const Expectation& expect,
                        const FeatureParams& params) noexcept {
  const ShiftStats s = ComputeShift(obs, expect, params);
  if (s.detected == 0) return kLocalizationNoReference;
  if (s.displaced == 0) return kLocalizationConsistent;
  if (s.displaced == s.detected && s.agree) return kLocalizationCommonShift;
  return kLocalizationPartialShift;
}

int ExternalFeature(const Observation& obs, const Expectation& expect,
                    const FeatureParams& params) noexcept {
  int in_view = 0;
  int gone = 0;
  int moved = 0;  // displaced in 3-D or toppled (onground changed)
  const PlaneMotion frame = SeenFrame(obs, expect, params);
  for (const ExpectedObject& e : expect.objects) {
    if (!InView(e, expect)) continue;
    ++in_view;
    const Eigen::Vector3d where = frame(e.p_W);
    const ObjectPercept* d = FindDetection(obs, e.object);
    if (d == nullptr) {
      if (!SomethingElseNear(obs, e.object, where, params.position_tolerance_m)) ++gone;
      continue;
    }
    if ((d->p_W - where).norm() > params.position_tolerance_m || d->onground != e.onground) {
      ++moved;
    }
  }
  if (in_view == 0) return kExternalNoReference;
  if (gone > 0) return kExternalGone;
  if (moved == 0) return kExternalAsExpected;
  const ShiftStats s = ComputeShift(obs, expect, params);
  if (s.detected >= 2 && s.displaced == s.detected && s.agree) return kExternalAllShifted;
  return kExternalDisplaced;
}

int ComputeFeature(FailureType type, int object, const Observation& obs,
                   const Expectation& expect, const FeatureParams& params) noexcept {
  switch (type) {
    case FailureType::kVision: return VisionFeature(object, obs, expect, params);
    case FailureType::kGripper: return GripperFeature(obs, expect, params);
    case FailureType::kLocalization: return LocalizationFeature(obs, expect, params);
    case FailureType::kExternal: return ExternalFeature(obs, expect, params);
  }
  return 0;
}

}  // namespace faultline::isolation
