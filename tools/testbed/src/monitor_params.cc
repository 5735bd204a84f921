// ValidateMonitorParams on its own: the scenario reader checks a scenario's monitor
// section with it, and builds without the simulator.
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "faultline/testbed/monitor.h"

namespace faultline::testbed {

void ValidateMonitorParams(const MonitorParams& p) {
  auto positive = [](const char* name, double v) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw std::invalid_argument(fmt::format("monitor: {} must be finite and > 0, got {}", name, v));
    }
  };
  positive("reach_min_m", p.reach_min_m);
  positive("reach_max_m", p.reach_max_m);
  positive("reach_lateral_m", p.reach_lateral_m);
  positive("place_tolerance_m", p.place_tolerance_m);
  positive("stack_tolerance_m", p.stack_tolerance_m);
  positive("at_location_m", p.at_location_m);
  positive("at_location_rad", p.at_location_rad);
  positive("anchor_gate_m", p.anchor_gate_m);
  positive("min_depth_m", p.min_depth_m);
  if (!(std::isfinite(p.visible_margin_px) && p.visible_margin_px >= 0.0)) {
    throw std::invalid_argument(fmt::format("monitor: visible_margin_px must be finite and >= 0, got {}", p.visible_margin_px));
  }
  positive("moved_tolerance_m", p.moved_tolerance_m);
  positive("pose_tolerance_m", p.pose_tolerance_m);
  positive("look_dwell_s", p.look_dwell_s);
  for (const auto& [name, v] : {std::pair{"debounce_ticks", p.debounce_ticks}, std::pair{"end_vote_frames", p.end_vote_frames}}) {
    if (v < 1) throw std::invalid_argument(fmt::format("monitor: {} must be >= 1, got {}", name, v));
  }
  if (!(p.min_grip_fraction > 0.0 && p.min_grip_fraction < 1.0)) {
    throw std::invalid_argument(fmt::format("monitor: min_grip_fraction must be in (0, 1), got {}", p.min_grip_fraction));
  }
  if (!(std::isfinite(p.max_grip_fraction) && p.max_grip_fraction > 1.0)) {
    throw std::invalid_argument(fmt::format("monitor: max_grip_fraction must be finite and > 1, got {}", p.max_grip_fraction));
  }
  if (p.reach_min_m >= p.reach_max_m) {
    throw std::invalid_argument(fmt::format("monitor: reach_min_m ({}) must be below reach_max_m ({})", p.reach_min_m,
                                            p.reach_max_m));
  }
}

}  // namespace faultline::testbed
