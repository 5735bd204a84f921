// PerceptionParams::Validate on its own: the scenario reader checks a scenario's
// perception section with it, and builds without PCL and OpenCV.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "faultline/perception/perception.h"

namespace faultline::perception {
namespace {

// Throws unless `ok`, naming the field, the rule it breaks and its value.
template <typename T>
void CheckParam(bool ok, const char* field, const std::string& rule, T value) {
  if (ok) return;
  std::ostringstream os;
  os << "perception: PerceptionParams::" << field << " must be " << rule << ", got " << value;
  throw std::invalid_argument(os.str());
}

void CheckPositive(const char* field, double value) {
  CheckParam(std::isfinite(value) && value > 0.0, field, "finite and > 0", value);
}

void CheckNonNegative(const char* field, double value) {
  CheckParam(std::isfinite(value) && value >= 0.0, field, "finite and >= 0", value);
}

void CheckUnitInterval(const char* field, double value) {
  CheckParam(value >= 0.0 && value <= 1.0, field, "in [0, 1]", value);
}

void CheckAtLeast(const char* field, int value, int min) {
  CheckParam(value >= min, field, ">= " + std::to_string(min), value);
}

}  // namespace

void PerceptionParams::Validate() const {
  CheckAtLeast("pixel_stride", pixel_stride, 1);
  CheckPositive("max_range_m", max_range_m);
  CheckNonNegative("depth_sigma_0_m", depth_sigma_0_m);
  CheckNonNegative("depth_sigma_quad_per_m", depth_sigma_quad_per_m);
  CheckPositive("plane_distance_m", plane_distance_m);
  CheckNonNegative("plane_band_sigmas", plane_band_sigmas);
  CheckParam(plane_max_tilt_deg >= 0.0 && plane_max_tilt_deg < 90.0, "plane_max_tilt_deg",
             "in [0, 90)", plane_max_tilt_deg);
  CheckAtLeast("plane_iterations", plane_iterations, 1);
  CheckAtLeast("ransac_sample_points", ransac_sample_points, 3);  // a plane needs 3 points
  CheckParam(min_plane_fraction > 0.0 && min_plane_fraction <= 1.0, "min_plane_fraction",
             "in (0, 1]", min_plane_fraction);
  CheckAtLeast("max_planes", max_planes, 0);
  CheckPositive("footprint_cell_m", footprint_cell_m);
  CheckAtLeast("footprint_rim_cells", footprint_rim_cells, 0);
  CheckPositive("cluster_tolerance_m", cluster_tolerance_m);
  CheckPositive("chroma_tolerance", chroma_tolerance);
  CheckAtLeast("min_segment_points", min_segment_points, 1);
  CheckParam(max_segment_points >= min_segment_points, "max_segment_points",
             ">= min_segment_points (" + std::to_string(min_segment_points) + ")",
             max_segment_points);
  CheckUnitInterval("top_percentile", top_percentile);
  CheckPositive("top_band_m", top_band_m);
  CheckNonNegative("top_band_sigmas", top_band_sigmas);
  CheckUnitInterval("bottom_percentile", bottom_percentile);
  std::ostringstream below_top;
  below_top << "<= top_percentile (" << top_percentile << ")";
  CheckParam(bottom_percentile <= top_percentile, "bottom_percentile", below_top.str(), bottom_percentile);
  CheckPositive("height_sigma_m", height_sigma_m);
  CheckPositive("chroma_sigma", chroma_sigma);
  CheckUnitInterval("min_template_overlap", min_template_overlap);
  CheckUnitInterval("min_match_score", min_match_score);
  CheckParam(yaw_extent_quantile >= 0.0 && yaw_extent_quantile < 0.5, "yaw_extent_quantile",
             "in [0, 0.5)", yaw_extent_quantile);
  CheckPositive("yaw_size_tolerance_m", yaw_size_tolerance_m);
  CheckParam(yaw_min_contrast >= 1.0 && std::isfinite(yaw_min_contrast), "yaw_min_contrast",
             ">= 1 and finite", yaw_min_contrast);
  CheckPositive("marker_chroma_tolerance", marker_chroma_tolerance);
  CheckPositive("marker_size_tolerance_m", marker_size_tolerance_m);
  CheckPositive("marker_cluster_m", marker_cluster_m);
  CheckNonNegative("stack_contact_m", stack_contact_m);
  CheckNonNegative("contact_force_N", contact_force_N);
}

}  // namespace faultline::perception
