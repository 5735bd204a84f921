// PerceptionParams validation: each impossible value is refused with a message that names
// the field and the value; the boundaries of each range are accepted.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "faultline/perception/perception.h"

namespace faultline::perception {
namespace {

struct BadValue {
  std::string field;
  std::function<void(PerceptionParams*)> set;
  std::string got;  // how the message prints the value
};

std::vector<BadValue> BadValues() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  return {
      {"pixel_stride", [](PerceptionParams* p) { p->pixel_stride = 0; }, "got 0"},
      {"max_range_m", [](PerceptionParams* p) { p->max_range_m = 0.0; }, "got 0"},
      {"max_range_m", [nan](PerceptionParams* p) { p->max_range_m = nan; }, "got nan"},
      {"max_range_m", [inf](PerceptionParams* p) { p->max_range_m = inf; }, "got inf"},
      {"depth_sigma_0_m", [](PerceptionParams* p) { p->depth_sigma_0_m = -0.001; }, "got -0.001"},
      {"depth_sigma_quad_per_m", [](PerceptionParams* p) { p->depth_sigma_quad_per_m = -1.0; },
       "got -1"},
      {"plane_distance_m", [](PerceptionParams* p) { p->plane_distance_m = -0.01; }, "got -0.01"},
      {"plane_band_sigmas", [](PerceptionParams* p) { p->plane_band_sigmas = -2.0; }, "got -2"},
      {"plane_max_tilt_deg", [](PerceptionParams* p) { p->plane_max_tilt_deg = -1.0; }, "got -1"},
      {"plane_max_tilt_deg", [](PerceptionParams* p) { p->plane_max_tilt_deg = 90.0; }, "got 90"},
      {"plane_iterations", [](PerceptionParams* p) { p->plane_iterations = 0; }, "got 0"},
      {"ransac_sample_points", [](PerceptionParams* p) { p->ransac_sample_points = 2; }, "got 2"},
      {"min_plane_fraction", [](PerceptionParams* p) { p->min_plane_fraction = 0.0; }, "got 0"},
      {"min_plane_fraction", [](PerceptionParams* p) { p->min_plane_fraction = 1.5; }, "got 1.5"},
      {"max_planes", [](PerceptionParams* p) { p->max_planes = -1; }, "got -1"},
      {"footprint_cell_m", [](PerceptionParams* p) { p->footprint_cell_m = 0.0; }, "got 0"},
      {"footprint_rim_cells", [](PerceptionParams* p) { p->footprint_rim_cells = -1; }, "got -1"},
      {"cluster_tolerance_m", [](PerceptionParams* p) { p->cluster_tolerance_m = -0.015; },
       "got -0.015"},
      {"chroma_tolerance", [](PerceptionParams* p) { p->chroma_tolerance = 0.0; }, "got 0"},
      {"min_segment_points", [](PerceptionParams* p) { p->min_segment_points = 0; }, "got 0"},
      {"max_segment_points", [](PerceptionParams* p) { p->max_segment_points = 24; }, "got 24"},
      {"top_percentile", [](PerceptionParams* p) { p->top_percentile = 1.1; }, "got 1.1"},
      {"top_percentile", [](PerceptionParams* p) { p->top_percentile = -0.1; }, "got -0.1"},
      {"top_band_m", [](PerceptionParams* p) { p->top_band_m = 0.0; }, "got 0"},
      {"top_band_sigmas", [](PerceptionParams* p) { p->top_band_sigmas = -1.0; }, "got -1"},
      {"bottom_percentile", [](PerceptionParams* p) { p->bottom_percentile = -0.02; },
       "got -0.02"},
      {"bottom_percentile", [](PerceptionParams* p) { p->bottom_percentile = 0.95; }, "got 0.95"},
      {"height_sigma_m", [](PerceptionParams* p) { p->height_sigma_m = 0.0; }, "got 0"},
      {"chroma_sigma", [](PerceptionParams* p) { p->chroma_sigma = -0.01; }, "got -0.01"},
      {"min_template_overlap", [](PerceptionParams* p) { p->min_template_overlap = 1.5; },
       "got 1.5"},
      {"min_match_score", [](PerceptionParams* p) { p->min_match_score = -0.1; }, "got -0.1"},
      {"min_match_score", [](PerceptionParams* p) { p->min_match_score = 1.1; }, "got 1.1"},
      {"yaw_extent_quantile", [](PerceptionParams* p) { p->yaw_extent_quantile = 0.5; }, "got 0.5"},
      {"yaw_size_tolerance_m", [](PerceptionParams* p) { p->yaw_size_tolerance_m = 0.0; }, "got 0"},
      {"yaw_min_contrast", [](PerceptionParams* p) { p->yaw_min_contrast = 0.9; }, "got 0.9"},
      {"stack_contact_m", [](PerceptionParams* p) { p->stack_contact_m = -0.024; }, "got -0.024"},
      {"contact_force_N", [](PerceptionParams* p) { p->contact_force_N = -0.5; }, "got -0.5"},
      {"contact_force_N", [nan](PerceptionParams* p) { p->contact_force_N = nan; }, "got nan"},
  };
}

TEST(PerceptionParams, DefaultsAreValid) { EXPECT_NO_THROW(PerceptionParams{}.Validate()); }

TEST(PerceptionParams, EachImpossibleValueIsRejectedNamingFieldAndValue) {
  for (const BadValue& bad : BadValues()) {
    PerceptionParams params;
    bad.set(&params);
    try {
      params.Validate();
      ADD_FAILURE() << bad.field << " (" << bad.got << ") was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find("PerceptionParams::" + bad.field + " "), std::string::npos)
          << message;
      EXPECT_NE(message.find(bad.got), std::string::npos) << message;
    }
  }
}

TEST(PerceptionParams, ConstructorRefusesImpossibleParams) {
  PerceptionParams params;
  params.cluster_tolerance_m = -0.015;
  EXPECT_THROW(Perception({}, params), std::invalid_argument);
}

TEST(PerceptionParams, RangeBoundariesAreAccepted) {
  PerceptionParams p;
  p.depth_sigma_0_m = 0.0;
  p.depth_sigma_quad_per_m = 0.0;
  p.plane_band_sigmas = 0.0;
  p.plane_max_tilt_deg = 0.0;
  p.ransac_sample_points = 3;
  p.min_plane_fraction = 1.0;
  p.max_planes = 0;
  p.footprint_rim_cells = 0;
  p.max_segment_points = p.min_segment_points;
  p.top_percentile = 1.0;
  p.top_band_sigmas = 0.0;
  p.bottom_percentile = 1.0;
  p.min_template_overlap = 0.0;
  p.min_match_score = 1.0;
  p.yaw_extent_quantile = 0.0;
  p.yaw_min_contrast = 1.0;
  p.stack_contact_m = 0.0;
  p.contact_force_N = 0.0;
  EXPECT_NO_THROW(p.Validate());
  p.top_percentile = 0.0;
  p.bottom_percentile = 0.0;
  p.min_template_overlap = 1.0;
  p.min_match_score = 0.0;
  EXPECT_NO_THROW(p.Validate());
}

}  // namespace
}  // namespace faultline::perception
