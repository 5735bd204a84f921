#include "faultline/perception/perception.h"

#include "chroma_clusters.h"
#include "frame_check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_perpendicular_plane.h>

namespace faultline::perception {

namespace {

using Point = pcl::PointXYZRGB;
using Cloud = pcl::PointCloud<Point>;
using Clusters = std::vector<pcl::PointIndices>;

// PCL's sample-consensus models seed their generator with a fixed 12345 (or the wall clock)
// and offer no setter; the generator is protected, so a thin subclass reseeds it per tick.
class SeededHorizontalPlane : public pcl::SampleConsensusModelPerpendicularPlane<Point> {
 public:
  SeededHorizontalPlane(const Cloud::ConstPtr& cloud, unsigned seed)
      : pcl::SampleConsensusModelPerpendicularPlane<Point>(cloud) {
    rng_alg_.seed(seed);
  }
};

void Check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

namespace internal {

void ValidateFrame(const RgbdFrame& f) {
  const auto pixels = static_cast<std::size_t>(std::max(f.width, 0)) * std::max(f.height, 0);
  std::ostringstream size;
  size << f.width << "x" << f.height;
  Check(f.width > 0 && f.height > 0, "perception: frame size must be positive, got " + size.str());
  Check(f.rgb8.size() == 3 * pixels, "perception: a " + size.str() + " frame needs " +
                                         std::to_string(3 * pixels) + " rgb8 bytes, got " +
                                         std::to_string(f.rgb8.size()));
  Check(f.depth_m.size() == pixels, "perception: a " + size.str() + " frame needs " +
                                        std::to_string(pixels) + " depth values, got " +
                                        std::to_string(f.depth_m.size()));
  const auto& k = f.intrinsics;
  std::ostringstream ks;
  ks << "fx=" << k.fx << " fy=" << k.fy << " cx=" << k.cx << " cy=" << k.cy;
  Check(std::isfinite(k.fx) && std::isfinite(k.fy) && k.fx > 0.0 && k.fy > 0.0 &&
            std::isfinite(k.cx) && std::isfinite(k.cy),
        "perception: intrinsics need finite fx, fy > 0 and finite cx, cy, got " + ks.str());
  Check(f.X_RC.matrix().allFinite(), "perception: X_RC is not finite");
}

}  // namespace internal

namespace {

using internal::ValidateFrame;

void ValidateTemplate(const ObjectTemplate& t, const std::string& name) {
  const auto pixels = static_cast<std::size_t>(std::max(t.width, 0)) * std::max(t.height, 0);
  Check(t.width > 0 && t.height > 0 && t.rgb8.size() == 3 * pixels && t.mask.size() == pixels,
        "perception: object '" + name + "': template must be non-empty with 3*w*h rgb8 and "
        "w*h mask bytes, got " + std::to_string(t.width) + "x" + std::to_string(t.height) +
        " with " + std::to_string(t.rgb8.size()) + " and " + std::to_string(t.mask.size()));
  Check(std::any_of(t.mask.begin(), t.mask.end(), [](std::uint8_t m) { return m != 0; }),
        "perception: object '" + name + "': template mask is empty");
}

double ModelHeight(const ObjectModel& m) { return m.size_m.z(); }

// Colour up to brightness: a matte object under white light keeps its chromaticity on
// faces lit differently, so segments split where objects of different colour touch.
Eigen::Vector2f Chroma(const Point& p) {
  const float sum = static_cast<float>(p.r) + p.g + p.b + 1.f;  // +1: black is defined
  return {p.r / sum, p.g / sum};
}

// The frame's returns in the believed world frame, each with its pixel and expected noise.
struct WorldCloud {
  std::shared_ptr<Cloud> points = std::make_shared<Cloud>();
  std::vector<int> pixel_of;    // v * w + u
  std::vector<float> sigma_of;  // expected depth noise of the point [m]
  std::vector<Eigen::Vector2f> chroma_of;  // Chroma of the point, once per frame
  std::vector<float> slope_u;   // BuildWorldCloud's scratch: each grid column's (u - cx) / fx
};

// Buffers of the support-plane stage.
struct PlaneScratch {
  pcl::Indices remaining;
  std::shared_ptr<Cloud> sample = std::make_shared<Cloud>();
  std::vector<char> footprint;
};

// Buffers of the clustering stages (markers, segments).
struct ClusterScratch {
  pcl::Indices indices;  // the points to cluster
  internal::GridClusterWorkspace grid;
  Clusters clusters;
};

// Support planes in the order RANSAC found them, each with its inliers (cloud indices).
struct SupportPlanes {
  std::vector<double> heights_m;
  std::vector<std::vector<int>> inliers;
};

// One cluster of non-plane points and what was measured on it.
struct Segment {
  std::vector<int> points;  // indices into the cloud
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
  double top_z = 0.0;
  double support_z = 0.0;
  bool on_plane = false;
  int model = isolation::kNoObject;  // the matched object, if any
  double score = 0.0;
  Eigen::Vector2f chroma = Eigen::Vector2f::Zero();  // the points' mean chromaticity (Chroma)
  std::optional<double> yaw_rad;  // a detected box's yaw modulo a quarter turn (FitBoxYaw)
};

// A possible detection: segment `segment` is model `model` with this score.
struct Candidate {
  double score;
  int segment;
  int model;
};

}  // namespace

struct PerceptionWorkspace::Impl {
  WorldCloud cloud;
  std::vector<char> removed;  // per cloud point: 1 if it belongs to a support
  PlaneScratch planes;
  ClusterScratch clusters;
  std::vector<float> zs;  // one segment's z values (also the yaw fit's projections)
  std::vector<Eigen::Vector2f> xy;  // one segment's x, y for the yaw fit
};

PerceptionWorkspace::PerceptionWorkspace() : impl_(std::make_unique<Impl>()) {}
PerceptionWorkspace::~PerceptionWorkspace() = default;

struct Perception::Templates {
  std::vector<cv::Mat> rgb;   // CV_8UC3 per model
  std::vector<cv::Mat> mask;  // CV_8UC1 per model
  std::vector<Eigen::Vector2f> chroma;  // per model, its masked pixels' mean (TemplateChroma)
};

namespace {

std::string Str(double value) {
  std::ostringstream os;
  os << value;
  return os.str();
}

}  // namespace

ObjectTemplate TemplateFromFrame(const RgbdFrame& frame) {
  ValidateFrame(frame);
  int u0 = frame.width, v0 = frame.height, u1 = -1, v1 = -1;
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      if (frame.depth_m[static_cast<std::size_t>(v) * frame.width + u] > 0.f) {
        u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
      }
    }
  }
  Check(u1 >= 0, "perception: template frame shows nothing (no depth return)");
  ObjectTemplate t;
  t.width = u1 - u0 + 1;
  t.height = v1 - v0 + 1;
  t.rgb8.resize(3 * static_cast<std::size_t>(t.width) * t.height);
  t.mask.resize(static_cast<std::size_t>(t.width) * t.height);
  for (int v = 0; v < t.height; ++v) {
    for (int u = 0; u < t.width; ++u) {
      const std::size_t src = static_cast<std::size_t>(v + v0) * frame.width + (u + u0);
      const std::size_t dst = static_cast<std::size_t>(v) * t.width + u;
      for (int c = 0; c < 3; ++c) t.rgb8[3 * dst + c] = frame.rgb8[3 * src + c];
      t.mask[dst] = frame.depth_m[src] > 0.f ? 255 : 0;
    }
  }
  return t;
}

namespace {

// Mean chromaticity (Chroma) of a template's masked pixels.
Eigen::Vector2f TemplateChroma(const ObjectTemplate& t) {
  Eigen::Vector2f sum = Eigen::Vector2f::Zero();
  int n = 0;
  for (std::size_t i = 0; i < t.mask.size(); ++i) {
    if (t.mask[i] == 0) continue;
    Point p;
    p.r = t.rgb8[3 * i], p.g = t.rgb8[3 * i + 1], p.b = t.rgb8[3 * i + 2];
    sum += Chroma(p);
    ++n;
  }
  return sum / static_cast<float>(std::max(n, 1));
}

}  // namespace

Perception::Perception(std::vector<ObjectModel> models, const PerceptionParams& params,
                       std::vector<MarkerModel> markers)
    : models_(std::move(models)),
      markers_(std::move(markers)),
      params_(params),
      templates_(std::make_unique<Templates>()) {
  // A RANSAC search that finds no second support plane (no table in view) is an
  // ordinary outcome here, not a warning for the console of a thousand-episode campaign.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  params_.Validate();
  for (const ObjectModel& m : models_) {
    std::ostringstream size;
    size << m.size_m.transpose();
    Check(m.size_m.allFinite() && (m.size_m.array() > 0.0).all(),
          "perception: object '" + m.name + "': size_m must be finite and positive, got [" +
              size.str() + "]");
    ValidateTemplate(m.appearance, m.name);
    const auto& t = m.appearance;
    templates_->rgb.push_back(
        cv::Mat(t.height, t.width, CV_8UC3, const_cast<std::uint8_t*>(t.rgb8.data())).clone());
    templates_->mask.push_back(
        cv::Mat(t.height, t.width, CV_8UC1, const_cast<std::uint8_t*>(t.mask.data())).clone());
    templates_->chroma.push_back(TemplateChroma(t));
  }
  const float min_separation = 2.0f * static_cast<float>(params_.marker_chroma_tolerance);
  for (const MarkerModel& m : markers_) {
    const std::string what = "perception: marker '" + m.name + "'";
    Check(m.center_xy_m.allFinite(), what + ": center_xy_m must be finite");
    Check(std::isfinite(m.diameter_m) && m.diameter_m > 0.0,
          what + ": diameter_m must be finite and positive, got " + Str(m.diameter_m));
    ValidateTemplate(m.appearance, m.name);
    const Eigen::Vector2f chroma = TemplateChroma(m.appearance);
    Check((chroma - Eigen::Vector2f::Constant(1.f / 3.f)).norm() >= min_separation,
          what + ": its colour is too close to grey to tell it from the floor");
    for (const ObjectModel& o : models_) {
      Check((chroma - TemplateChroma(o.appearance)).norm() >= min_separation,
            what + ": its colour is too close to object '" + o.name + "'s");
    }
    marker_chroma_.push_back(chroma);
  }
  // OpenCV's parallel_for would spread resize and matchTemplate over all cores; campaign
  // workers own one core each, and serial runs are reproducible.
  cv::setNumThreads(0);
}

Perception::~Perception() = default;

namespace {

// Stage 1: depth -> cloud in the believed world frame, remembering each point's pixel.
void BuildWorldCloud(const RgbdFrame& frame, const Eigen::Isometry3d& X_WR_believed,
                     const PerceptionParams& p, WorldCloud* out) {
  const int w = frame.width;
  const int h = frame.height;
  const auto& k = frame.intrinsics;
  const Eigen::Isometry3f X_WC = (X_WR_believed * frame.X_RC).cast<float>();
  Cloud& cloud = *out->points;
  cloud.clear();
  out->pixel_of.clear();
  out->sigma_of.clear();
  out->chroma_of.clear();
  const int s = p.pixel_stride;
  cloud.reserve(static_cast<std::size_t>(w / s + 1) * (h / s + 1));
  // Each column's and row's ray slope, (u - cx) / fx as a float, once per image instead of
  // once per pixel.
  std::vector<float>& slope_u = out->slope_u;
  slope_u.clear();
  for (int u = 0; u < w; u += s) slope_u.push_back(static_cast<float>((u - k.cx) / k.fx));
  for (int v = 0; v < h; v += s) {
    const auto slope_v = static_cast<float>((v - k.cy) / k.fy);
    for (int u = 0, column = 0; u < w; u += s, ++column) {
      const int idx = v * w + u;
      const float z = frame.depth_m[idx];
      if (!(z > 0.f) || z > p.max_range_m) continue;  // also drops NaN
      const Eigen::Vector3f p_C(slope_u[static_cast<std::size_t>(column)] * z, slope_v * z, z);
      const Eigen::Vector3f p_W = X_WC * p_C;
      Point pt;
      pt.x = p_W.x(), pt.y = p_W.y(), pt.z = p_W.z();
      pt.r = frame.rgb8[3 * idx], pt.g = frame.rgb8[3 * idx + 1], pt.b = frame.rgb8[3 * idx + 2];
      cloud.push_back(pt);
      out->pixel_of.push_back(idx);
      out->chroma_of.push_back(Chroma(pt));
      out->sigma_of.push_back(
          static_cast<float>(p.depth_sigma_0_m + p.depth_sigma_quad_per_m * z * z));
    }
  }
}

// Stage 2a: up to max_planes horizontal planes, removed from the cloud in turn. RANSAC runs
// on an even subsample (its cost is iterations x points), then the plane's inliers are
// taken from the whole cloud.
SupportPlanes FindSupportPlanes(const WorldCloud& cloud, const PerceptionParams& p,
                                std::uint64_t seed, PlaneScratch* scratch,
                                std::vector<char>* removed) {
  const Cloud& points = *cloud.points;
  const int n_points = static_cast<int>(points.size());
  // A plane needs 3 points; min_plane_fraction may ask for more.
  const std::size_t min_inliers =
      std::max<std::size_t>(static_cast<std::size_t>(p.min_plane_fraction * n_points), 3);
  SupportPlanes planes;
  for (int plane = 0; plane < p.max_planes; ++plane) {
    auto& remaining = scratch->remaining;
    remaining.clear();
    for (int i = 0; i < n_points; ++i) {
      if (!(*removed)[i]) remaining.push_back(i);
    }
    if (remaining.size() < min_inliers) break;
    // The model gets a cloud of its own: given the full cloud it would first index all of it.
    Cloud& sample = *scratch->sample;
    sample.clear();
    const std::size_t step = std::max<std::size_t>(
        1, remaining.size() / static_cast<std::size_t>(p.ransac_sample_points));
    for (std::size_t i = 0; i < remaining.size(); i += step) sample.push_back(points[remaining[i]]);
    auto model = std::make_shared<SeededHorizontalPlane>(
        scratch->sample, static_cast<unsigned>(seed ^ (seed >> 32)) + static_cast<unsigned>(plane));
    model->setAxis(Eigen::Vector3f::UnitZ());
    model->setEpsAngle(p.plane_max_tilt_deg * std::numbers::pi / 180.0);
    pcl::RandomSampleConsensus<Point> ransac(model, p.plane_distance_m);
    ransac.setMaxIterations(p.plane_iterations);
    ransac.setNumberOfThreads(-1);  // serial: deterministic, one core per worker
    if (!ransac.computeModel()) break;
    Eigen::VectorXf coeffs;
    ransac.getModelCoefficients(coeffs);
    // A degenerate fit (no usable normal): nothing more to remove.
    constexpr float kMinNormalZ = 1e-6f;
    if (coeffs.size() != 4 || std::abs(coeffs[2]) < kMinNormalZ) break;
    // Least-squares height from the inliers of the whole cloud: the plane is horizontal by
    // construction, so its height is the mean inlier z.
    std::vector<int> inliers;
    double z_sum = 0.0;
    const float normal_norm = coeffs.head<3>().norm();
    for (const int i : remaining) {
      const Point& q = points[i];
      const float dist = coeffs[0] * q.x + coeffs[1] * q.y + coeffs[2] * q.z + coeffs[3];
      if (std::abs(dist / normal_norm) <
          p.plane_distance_m + p.plane_band_sigmas * cloud.sigma_of[i]) {
        inliers.push_back(i);
        z_sum += q.z;
      }
    }
    if (inliers.size() < min_inliers) break;
    for (const int i : inliers) (*removed)[i] = 1;
    planes.heights_m.push_back(z_sum / static_cast<double>(inliers.size()));
    planes.inliers.push_back(std::move(inliers));
  }
  return planes;
}

// Stage 2b: a raised support (table) has a body below its top: points under the top's
// footprint belong to the support, not to segments. The footprint is the top's inliers on
// a grid of footprint_cell_m, grown by footprint_rim_cells for the rim.
void RemoveSupportBodies(const WorldCloud& cloud, const SupportPlanes& planes,
                         const PerceptionParams& p, std::vector<char>* footprint,
                         std::vector<char>* removed) {
  if (planes.heights_m.empty()) return;
  const Cloud& points = *cloud.points;
  const double ground_z = *std::min_element(planes.heights_m.begin(), planes.heights_m.end());
  const double cell_m = p.footprint_cell_m;
  const int rim = p.footprint_rim_cells;
  auto cell_of = [cell_m](const Point& q) {
    return Eigen::Array2i(static_cast<int>(std::floor(q.x / cell_m)),
                          static_cast<int>(std::floor(q.y / cell_m)));
  };
  for (std::size_t pi = 0; pi < planes.heights_m.size(); ++pi) {
    const double top_z = planes.heights_m[pi];
    if (top_z == ground_z) continue;
    Eigen::Array2i lo_cell = Eigen::Array2i::Constant(std::numeric_limits<int>::max());
    Eigen::Array2i hi_cell = Eigen::Array2i::Constant(std::numeric_limits<int>::min());
    for (const int i : planes.inliers[pi]) {
      lo_cell = lo_cell.min(cell_of(points[i]));
      hi_cell = hi_cell.max(cell_of(points[i]));
    }
    lo_cell -= rim;
    hi_cell += rim;
    const Eigen::Array2i dims = hi_cell - lo_cell + 1;
    footprint->assign(static_cast<std::size_t>(dims.x()) * dims.y(), 0);
    for (const int i : planes.inliers[pi]) {
      const Eigen::Array2i c = cell_of(points[i]) - lo_cell;
      for (int dx = -rim; dx <= rim; ++dx) {
        for (int dy = -rim; dy <= rim; ++dy) {
          (*footprint)[static_cast<std::size_t>(c.x() + dx) * dims.y() + (c.y() + dy)] = 1;
        }
      }
    }
    for (int i = 0; i < static_cast<int>(points.size()); ++i) {
      const Point& q = points[i];
      if ((*removed)[i] || q.z >= top_z) continue;
      const Eigen::Array2i c = cell_of(q) - lo_cell;
      if ((c >= 0).all() && (c < dims).all() &&
          (*footprint)[static_cast<std::size_t>(c.x()) * dims.y() + c.y()] != 0) {
        (*removed)[i] = 1;
      }
    }
  }
}

// Stage 2: support-plane removal. Marks in `removed` the points of the support planes and
// of the bodies below raised ones; returns the planes' heights, lowest first.
std::vector<double> RemoveSupports(const WorldCloud& cloud, const PerceptionParams& p,
                                   std::uint64_t seed, PlaneScratch* scratch,
                                   std::vector<char>* removed) {
  removed->assign(cloud.points->size(), 0);
  SupportPlanes planes = FindSupportPlanes(cloud, p, seed, scratch, removed);
  RemoveSupportBodies(cloud, planes, p, &scratch->footprint, removed);
  std::sort(planes.heights_m.begin(), planes.heights_m.end());
  return std::move(planes.heights_m);
}

// Colour-aware Euclidean clustering of `indices`: neighbours within `tolerance_m` whose
// chromaticities differ by less than `chroma_tolerance` join one cluster (stages 2c and 3).
// pcl::ConditionalEuclideanClustering's clusters exactly, found on a grid instead of a kd-tree
// (chroma_clusters.h).
const Clusters& ChromaClusters(const WorldCloud& cloud, const pcl::Indices& indices, double tolerance_m,
                                           double chroma_tolerance, int min_size, int max_size, ClusterScratch* scratch) {
  const float tol = static_cast<float>(chroma_tolerance);
  internal::ChromaGridClusters(
      *cloud.points, indices, static_cast<float>(tolerance_m), min_size, max_size,
      [tol, &chroma = cloud.chroma_of](int a, int b) {
        return (chroma[static_cast<std::size_t>(a)] - chroma[static_cast<std::size_t>(b)]).norm() < tol;
      },
      &scratch->grid,
      &scratch->clusters);
  return scratch->clusters;
}

// Stage 2c: reference markers among the support points (PerceptionParams, "Reference
// markers"). Each cluster of points of one marker colour, as wide as the marker both ways,
// is the marker of that colour nearest to it in the map; its centre is the midpoint of its
// robust extents (an object standing on it hides its middle, not its rim).
std::vector<isolation::MarkerPercept> DetectMarkers(const WorldCloud& cloud, const std::vector<char>& removed,
                                                    const std::vector<MarkerModel>& markers,
                                                    const std::vector<Eigen::Vector2f>& marker_chroma,
                                                    const PerceptionParams& p,
                                                    ClusterScratch* scratch, std::vector<float>* values) {
  std::vector<isolation::MarkerPercept> out;
  if (markers.empty()) return out;
  const Cloud& points = *cloud.points;
  const float tol = static_cast<float>(p.marker_chroma_tolerance);
  auto colour_of = [&](int i) {
    const Eigen::Vector2f& c = cloud.chroma_of[static_cast<std::size_t>(i)];
    for (std::size_t m = 0; m < markers.size(); ++m) {
      if ((c - marker_chroma[m]).norm() < tol) return static_cast<int>(m);
    }
    return -1;
  };
  pcl::Indices& indices = scratch->indices;
  indices.clear();
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (removed[i] && colour_of(i) >= 0) indices.push_back(i);
  }
  if (indices.empty()) return out;
  const Clusters& clusters = ChromaClusters(cloud, indices, p.marker_cluster_m, p.marker_chroma_tolerance,
                                                        p.min_segment_points, static_cast<int>(indices.size()), scratch);
  // Per marker, the cluster nearest to its map position so far (two clusters on one marker:
  // the nearer is it) and that distance.
  std::vector<std::optional<std::pair<double, isolation::MarkerPercept>>> best(markers.size());
  for (const auto& c : clusters) {
    // Robust extents along x and y, as FitBoxYaw's.
    Eigen::Vector2d lo, hi;
    for (int axis = 0; axis < 2; ++axis) {
      values->clear();
      for (const int i : c.indices) values->push_back(axis == 0 ? points[i].x : points[i].y);
      const double last = static_cast<double>(values->size() - 1);
      const auto k_lo = static_cast<std::ptrdiff_t>(p.yaw_extent_quantile * last);
      const auto k_hi = static_cast<std::ptrdiff_t>((1.0 - p.yaw_extent_quantile) * last);
      std::nth_element(values->begin(), values->begin() + k_lo, values->end());
      lo[axis] = (*values)[static_cast<std::size_t>(k_lo)];
      std::nth_element(values->begin(), values->begin() + k_hi, values->end());
      hi[axis] = (*values)[static_cast<std::size_t>(k_hi)];
    }
    const Eigen::Vector2d centre = 0.5 * (lo + hi);
    const Eigen::Vector2f& colour = cloud.chroma_of[static_cast<std::size_t>(c.indices.front())];
    int nearest = -1;
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < markers.size(); ++m) {
      if ((colour - marker_chroma[m]).norm() >= tol) continue;
      const double d = (centre - markers[m].center_xy_m).norm();
      if (d < nearest_distance) nearest = static_cast<int>(m), nearest_distance = d;
    }
    if (nearest < 0) continue;
    const double diameter = markers[static_cast<std::size_t>(nearest)].diameter_m;
    const Eigen::Vector2d extent = hi - lo;
    if ((extent.array() - diameter).abs().maxCoeff() > p.marker_size_tolerance_m) continue;
    auto& kept = best[static_cast<std::size_t>(nearest)];
    if (kept && nearest_distance >= kept->first) continue;
    double z = 0.0;
    for (const int i : c.indices) z += points[i].z;
    kept.emplace(nearest_distance, isolation::MarkerPercept{
        nearest, Eigen::Vector3d(centre.x(), centre.y(), z / static_cast<double>(c.indices.size()))});
  }
  for (const auto& kept : best) {
    if (kept) out.push_back(kept->second);  // marker order
  }
  return out;
}

// Stage 3: colour-aware Euclidean clustering of the points no support took.
std::vector<Segment> ClusterSegments(const WorldCloud& cloud, const std::vector<char>& removed,
                                     const PerceptionParams& p, ClusterScratch* scratch) {
  const int n_points = static_cast<int>(cloud.points->size());
  pcl::Indices& object_indices = scratch->indices;
  object_indices.clear();
  for (int i = 0; i < n_points; ++i) {
    if (!removed[i]) object_indices.push_back(i);
  }
  std::vector<Segment> segments;
  if (object_indices.empty()) return segments;
  const Clusters& clusters = ChromaClusters(cloud, object_indices, p.cluster_tolerance_m, p.chroma_tolerance,
                                                        p.min_segment_points, std::min(n_points, p.max_segment_points), scratch);
  for (const auto& c : clusters) {
    Segment seg;
    seg.points.assign(c.indices.begin(), c.indices.end());
    segments.push_back(std::move(seg));
  }
  return segments;
}

// Stage 4: geometry and colour of one segment. The camera sees the front and top of an
// object, so the mean of its points lies towards the camera; the top face is seen whole from
// above, so its points give the centre in x, y, and the support below the object gives the
// bottom. Its colour: the points' mean chromaticity.
void MeasureSegment(const WorldCloud& cloud, const std::vector<double>& plane_heights_m,
                    const PerceptionParams& p, std::vector<float>* zs, Segment* seg) {
  const Cloud& points = *cloud.points;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo;
  Eigen::Vector2f chroma_sum = Eigen::Vector2f::Zero();
  for (const int i : seg->points) {
    const Eigen::Vector3d q = points[i].getVector3fMap().cast<double>();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    chroma_sum += cloud.chroma_of[static_cast<std::size_t>(i)];
  }
  seg->chroma = chroma_sum / static_cast<float>(seg->points.size());
  // The top: a high percentile of z rather than the maximum, which noise inflates; the band
  // below it is widened by the expected noise so it still holds the top face.
  zs->clear();
  double sigma = 0.0;
  for (const int i : seg->points) zs->push_back(points[i].z), sigma += cloud.sigma_of[i];
  sigma /= static_cast<double>(seg->points.size());
  const auto nth = zs->begin() + static_cast<std::ptrdiff_t>(
                                     p.top_percentile * static_cast<double>(zs->size() - 1));
  std::nth_element(zs->begin(), nth, zs->end());
  const double band = p.top_band_m + p.top_band_sigmas * sigma;
  Eigen::Vector3d top_sum = Eigen::Vector3d::Zero();
  int n_top = 0;
  for (const int i : seg->points) {
    const Point& q = points[i];
    if (q.z >= *nth - band) top_sum += q.getVector3fMap().cast<double>(), ++n_top;
  }
  const Eigen::Vector2d xy = top_sum.head<2>() / n_top;
  seg->top_z = top_sum.z() / n_top;
  const auto low = zs->begin() + static_cast<std::ptrdiff_t>(
                                     p.bottom_percentile * static_cast<double>(zs->size() - 1));
  std::nth_element(zs->begin(), low, zs->end());
  const double bottom_z = *low;
  // Resting on a removed plane if its lowest points reach down to that plane's band (the
  // band itself went with the plane), else on whatever its lowest points touch.
  seg->support_z = bottom_z;
  const double plane_band = p.plane_distance_m + p.plane_band_sigmas * sigma;
  for (const double z_plane : plane_heights_m) {
    if (bottom_z >= z_plane - plane_band &&
        bottom_z <= z_plane + plane_band + p.plane_distance_m) {
      seg->support_z = z_plane;
      seg->on_plane = true;
    }
  }
  seg->p_W = Eigen::Vector3d(xy.x(), xy.y(), 0.5 * (seg->top_z + seg->support_z));
  seg->extent_m =
      Eigen::Vector3d(hi.x() - lo.x(), hi.y() - lo.y(), seg->top_z - seg->support_z);
}

// The segment's pixels in the image: the bounding rectangle `roi` and, within it, a mask of
// the segment. Each cloud point stands for a stride x stride block of pixels.
cv::Mat SegmentMask(const Segment& seg, const WorldCloud& cloud, int width, int height,
                    int stride, cv::Rect* roi) {
  int u0 = width, v0 = height, u1 = 0, v1 = 0;
  for (const int i : seg.points) {
    const int u = cloud.pixel_of[i] % width, v = cloud.pixel_of[i] / width;
    u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
  }
  u1 = std::min(width - 1, u1 + stride - 1);
  v1 = std::min(height - 1, v1 + stride - 1);
  *roi = cv::Rect(u0, v0, u1 - u0 + 1, v1 - v0 + 1);
  cv::Mat mask = cv::Mat::zeros(roi->size(), CV_8UC1);
  for (const int i : seg.points) {
    const int u = cloud.pixel_of[i] % width - u0, v = cloud.pixel_of[i] / width - v0;
    mask(cv::Rect(u, v, std::min(stride, roi->width - u), std::min(stride, roi->height - v))) =
        255;
  }
  return mask;
}

// Appearance score in [0, 1] of a template on a segment's crop: normalised cross-correlation
// over the pixels both the segment and the resized template cover; nullopt when they
// overlap too little for the correlation to say anything about the object's shape.
std::optional<double> AppearanceScore(const cv::Mat& crop, const cv::Mat& seg_mask,
                                      const cv::Mat& template_rgb, const cv::Mat& template_mask,
                                      const PerceptionParams& p) {
  cv::Mat templ, templ_mask;
  cv::resize(template_rgb, templ, crop.size(), 0, 0, cv::INTER_AREA);
  cv::resize(template_mask, templ_mask, crop.size(), 0, 0, cv::INTER_NEAREST);
  cv::Mat both;
  cv::bitwise_and(seg_mask, templ_mask, both);
  if (cv::countNonZero(both) < p.min_template_overlap * cv::countNonZero(seg_mask)) {
    return std::nullopt;
  }
  cv::Mat mask3;
  cv::merge(std::vector<cv::Mat>{both, both, both}, mask3);
  cv::Mat result;
  cv::matchTemplate(crop, templ, result, cv::TM_CCORR_NORMED, mask3);
  return std::clamp(static_cast<double>(result.at<float>(0, 0)), 0.0, 1.0);
}

// Stage 5: detection. Each segment is scored against each model (appearance times
// Gaussian agreements of the segment's height and mean chromaticity with the model's); then
// each object is in one place and each segment is one object: best scores first.
void DetectObjects(const RgbdFrame& frame, const WorldCloud& cloud,
                   const std::vector<ObjectModel>& models, const std::vector<cv::Mat>& template_rgb,
                   const std::vector<cv::Mat>& template_mask, const std::vector<Eigen::Vector2f>& template_chroma,
                   const PerceptionParams& p, std::vector<Segment>* segments) {
  std::vector<Candidate> candidates;
  const cv::Mat image(frame.height, frame.width, CV_8UC3,
                      const_cast<std::uint8_t*>(frame.rgb8.data()));
  for (int si = 0; si < static_cast<int>(segments->size()); ++si) {
    const Segment& seg = (*segments)[si];
    cv::Rect roi;
    const cv::Mat seg_mask =
        SegmentMask(seg, cloud, frame.width, frame.height, p.pixel_stride, &roi);
    const cv::Mat crop = image(roi);
    for (int mi = 0; mi < static_cast<int>(models.size()); ++mi) {
      const double dh = (seg.extent_m.z() - ModelHeight(models[mi])) / p.height_sigma_m;
      const double dc = (seg.chroma - template_chroma[static_cast<std::size_t>(mi)]).norm() / p.chroma_sigma;
      const double agreement = std::exp(-0.5 * (dh * dh + dc * dc));
      if (agreement < p.min_match_score) continue;  // appearance <= 1 cannot lift it
      const std::optional<double> appearance =
          AppearanceScore(crop, seg_mask, template_rgb[static_cast<std::size_t>(mi)],
                          template_mask[static_cast<std::size_t>(mi)], p);
      if (!appearance) continue;
      const double score = *appearance * agreement;
      if (score >= p.min_match_score) candidates.push_back({score, si, mi});
    }
  }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.score != b.score ? a.score > b.score
                              : (a.segment != b.segment ? a.segment < b.segment : a.model < b.model);
  });
  std::vector<char> model_taken(models.size(), 0);
  for (const Candidate& c : candidates) {
    Segment& seg = (*segments)[c.segment];
    if (seg.model != isolation::kNoObject || model_taken[c.model]) continue;
    seg.model = c.model;
    seg.score = c.score;
    model_taken[c.model] = 1;
  }
}

// Perimeter of the robust bounding rectangle of `xy` rotated by -yaw, and its sides.
double RobustPerimeter(const std::vector<Eigen::Vector2f>& xy, double yaw, double quantile,
                       std::vector<float>* scratch, Eigen::Vector2d* sides) {
  const float c = static_cast<float>(std::cos(yaw)), s = static_cast<float>(std::sin(yaw));
  const auto n = static_cast<std::ptrdiff_t>(xy.size());
  const auto lo = static_cast<std::ptrdiff_t>(quantile * static_cast<double>(n - 1));
  const std::ptrdiff_t hi = n - 1 - lo;
  for (int axis = 0; axis < 2; ++axis) {
    scratch->clear();
    for (const Eigen::Vector2f& q : xy) {
      scratch->push_back(axis == 0 ? c * q.x() + s * q.y() : -s * q.x() + c * q.y());
    }
    std::nth_element(scratch->begin(), scratch->begin() + hi, scratch->end());
    const float top = (*scratch)[static_cast<std::size_t>(hi)];
    std::nth_element(scratch->begin(), scratch->begin() + lo, scratch->begin() + hi);
    (*sides)[axis] = static_cast<double>(top - (*scratch)[static_cast<std::size_t>(lo)]);
  }
  return 2.0 * (sides->x() + sides->y());
}

// A box's yaw modulo a quarter turn from its segment's footprint (PerceptionParams, "Yaw of
// a detected box"): the smallest robust perimeter over a 3-degree grid of the quarter turn,
// refined on a 0.25-degree grid around it; nullopt unless the sides match the model's and
// the minimum is decisive.
std::optional<double> FitBoxYaw(const WorldCloud& cloud, const Segment& seg, const ObjectModel& model,
                                const PerceptionParams& p, std::vector<Eigen::Vector2f>* xy,
                                std::vector<float>* scratch) {
  if (model.shape != ObjectShape::kBox) return std::nullopt;
  xy->clear();
  for (const int i : seg.points) xy->push_back((*cloud.points)[i].getVector3fMap().head<2>());
  if (static_cast<int>(xy->size()) < p.min_segment_points) return std::nullopt;
  constexpr double kQuarter = std::numbers::pi / 2.0;
  constexpr double kDeg = std::numbers::pi / 180.0;
  Eigen::Vector2d sides;
  double best_yaw = 0.0, best = std::numeric_limits<double>::infinity();
  auto consider = [&](double yaw) {
    const double perimeter = RobustPerimeter(*xy, yaw, p.yaw_extent_quantile, scratch, &sides);
    if (perimeter < best) best = perimeter, best_yaw = yaw;
  };
  for (int k = 0; k < 30; ++k) consider(-kQuarter / 2.0 + 3.0 * k * kDeg);
  const double coarse = best_yaw;
  for (int k = -11; k <= 11; ++k) consider(coarse + 0.25 * k * kDeg);
  const double best_perimeter = RobustPerimeter(*xy, best_yaw, p.yaw_extent_quantile, scratch, &sides);
  Eigen::Vector2d other;
  const double across = RobustPerimeter(*xy, best_yaw + kQuarter / 2.0, p.yaw_extent_quantile, scratch, &other);
  if (across < p.yaw_min_contrast * best_perimeter) return std::nullopt;
  const Eigen::Vector2d model_sides = model.size_m.head<2>();
  const bool fits = (sides - model_sides).cwiseAbs().maxCoeff() <= p.yaw_size_tolerance_m ||
                    (sides - model_sides.reverse()).cwiseAbs().maxCoeff() <= p.yaw_size_tolerance_m;
  if (!fits) return std::nullopt;
  return std::remainder(best_yaw, kQuarter);
}

// Whether a segment that matched no template has the geometry of model `m`: the height the
// detection's agreement accepts (height_sigma_m, min_match_score, as DetectObjects gates a
// candidate before its appearance), and a footprint no wider than the model's turned any way
// (its horizontal diagonal, plus yaw_size_tolerance_m for the noise on the extent) nor
// narrower than half its narrowest side (a sliver, such as a finger, is no object seen in
// part). A colour fault changes how an object looks, not its shape.
bool ShapedLike(const Segment& seg, const ObjectModel& m, const PerceptionParams& p) {
  const double dh = (seg.extent_m.z() - ModelHeight(m)) / p.height_sigma_m;
  if (std::exp(-0.5 * dh * dh) < p.min_match_score) return false;
  const Eigen::Vector2d sides = m.size_m.head<2>();
  const double wide = std::max(seg.extent_m.x(), seg.extent_m.y());
  const double narrow = std::min(seg.extent_m.x(), seg.extent_m.y());
  return wide <= sides.norm() + p.yaw_size_tolerance_m && narrow >= 0.5 * sides.minCoeff();
}

// Whether a segment's colour agrees with a model's (`template_chroma`, its template's mean
// chromaticity): the segment's mean chromaticity within the agreement the detection accepts
// (chroma_sigma, min_match_score, as DetectObjects gates a candidate before its appearance).
// Of an object seen in part, whose height and outline the pads cut (one held in the hand),
// the colour is what is left to say which object it is.
bool ColouredLike(const Segment& seg, const Eigen::Vector2f& template_chroma, const PerceptionParams& p) {
  const double dc = (seg.chroma - template_chroma).norm() / p.chroma_sigma;
  return std::exp(-0.5 * dc * dc) >= p.min_match_score;
}

// clear(o) fails when another segment rests on top of segment `si`: its bottom is near the
// top of `si` and its centre lies within the footprint of `si`.
bool CoveredByOther(const std::vector<Segment>& segments, int si, const PerceptionParams& p) {
  const Segment& a = segments[si];
  // The reach: half the footprint seen, plus the offset of a top-band centre when the top is
  // hidden (then only the front faces' upper rim is seen, up to half a side away).
  const double reach = std::max(a.extent_m.x(), a.extent_m.y());
  for (int j = 0; j < static_cast<int>(segments.size()); ++j) {
    const Segment& b = segments[j];
    if (j == si) continue;
    const bool above = b.support_z >= a.top_z - p.stack_contact_m && b.top_z > a.top_z;
    if (above && (b.p_W.head<2>() - a.p_W.head<2>()).norm() <= reach) return true;
  }
  return false;
}

// Stage 6: predicates. object(o) with clear(o) and onground(o) for each detection,
// segment(s) for the rest with the objects each is shaped and coloured like, handempty and holding(o)
// from the pads, the finger gap from the encoders. `label_of_segment` receives each
// segment's index in the output (detections first, then segments).
isolation::Observation MakeObservation(double time_s, const std::vector<Segment>& segments,
                                       const std::vector<ObjectModel>& models,
                                       const std::vector<Eigen::Vector2f>& template_chroma,
                                       const GripperSensors& gripper, const PerceptionParams& p,
                                       std::vector<int>* label_of_segment) {
  isolation::Observation obs;
  obs.time_s = time_s;
  label_of_segment->assign(segments.size(), 0);
  for (int si = 0; si < static_cast<int>(segments.size()); ++si) {
    const Segment& seg = segments[si];
    if (seg.model == isolation::kNoObject) continue;
    isolation::ObjectPercept o;
    o.object = seg.model;
    // The model's height is better than the measured top, which the noise spreads.
    o.p_W = Eigen::Vector3d(seg.p_W.x(), seg.p_W.y(),
                            seg.support_z + 0.5 * ModelHeight(models[seg.model]));
    o.score = seg.score;
    o.clear = !CoveredByOther(segments, si, p);
    o.onground = seg.on_plane;
    o.yaw_rad = seg.yaw_rad;
    (*label_of_segment)[si] = static_cast<int>(obs.objects.size());
    obs.objects.push_back(o);
  }
  for (int si = 0; si < static_cast<int>(segments.size()); ++si) {
    const Segment& seg = segments[si];
    if (seg.model != isolation::kNoObject) continue;
    isolation::SegmentPercept sp;
    sp.p_W = seg.p_W;
    sp.extent_m = seg.extent_m;
    sp.num_points = static_cast<int>(seg.points.size());
    for (int mi = 0; mi < static_cast<int>(models.size()); ++mi) {
      if (ShapedLike(seg, models[static_cast<std::size_t>(mi)], p)) sp.shaped_like.push_back(mi);
      if (ColouredLike(seg, template_chroma[static_cast<std::size_t>(mi)], p)) sp.coloured_like.push_back(mi);
    }
    (*label_of_segment)[si] = static_cast<int>(obs.objects.size() + obs.segments.size());
    obs.segments.push_back(sp);
  }
  obs.grip_force_N = gripper.left_N + gripper.right_N;
  obs.handempty = !(gripper.left_N >= p.contact_force_N && gripper.right_N >= p.contact_force_N);
  obs.holding = obs.handempty ? isolation::kNoObject : gripper.grasp_object;
  obs.finger_gap_m = gripper.finger_gap_m;
  return obs;
}

// The labelled cloud and the plane heights behind one Observation.
void FillDebug(const WorldCloud& cloud, const std::vector<char>& removed,
               const std::vector<Segment>& segments, const std::vector<int>& label_of_segment,
               const std::vector<double>& plane_heights_m, PerceptionDebug* debug) {
  const int n_points = static_cast<int>(cloud.points->size());
  debug->plane_heights_m = plane_heights_m;
  debug->cloud.resize(n_points);
  std::vector<int> label(n_points, kNoiseLabel);
  for (int i = 0; i < n_points; ++i) {
    if (removed[i]) label[i] = kPlaneLabel;
  }
  for (int si = 0; si < static_cast<int>(segments.size()); ++si) {
    for (const int i : segments[si].points) label[i] = label_of_segment[si];
  }
  for (int i = 0; i < n_points; ++i) {
    const Point& q = (*cloud.points)[i];
    debug->cloud[i] = {q.getVector3fMap(), q.r, q.g, q.b, label[i]};
  }
}

}  // namespace

isolation::Observation Perception::Perceive(const RgbdFrame& frame,
                                            const Eigen::Isometry3d& X_WR_believed,
                                            const GripperSensors& gripper, std::uint64_t seed,
                                            PerceptionWorkspace* workspace,
                                            PerceptionDebug* debug) const {
  ValidateFrame(frame);
  Check(workspace != nullptr, "perception: Perceive needs a PerceptionWorkspace, got null");
  PerceptionWorkspace::Impl& ws = *workspace->impl_;
  BuildWorldCloud(frame, X_WR_believed, params_, &ws.cloud);
  const std::vector<double> plane_heights_m =
      RemoveSupports(ws.cloud, params_, seed, &ws.planes, &ws.removed);
  std::vector<isolation::MarkerPercept> markers = DetectMarkers(
      ws.cloud, ws.removed, markers_, marker_chroma_, params_, &ws.clusters, &ws.zs);
  std::vector<Segment> segments =
      ClusterSegments(ws.cloud, ws.removed, params_, &ws.clusters);
  for (Segment& seg : segments) MeasureSegment(ws.cloud, plane_heights_m, params_, &ws.zs, &seg);
  DetectObjects(frame, ws.cloud, models_, templates_->rgb, templates_->mask, templates_->chroma, params_, &segments);
  for (Segment& seg : segments) {
    if (seg.model == isolation::kNoObject) continue;
    seg.yaw_rad = FitBoxYaw(ws.cloud, seg, models_[seg.model], params_, &ws.xy, &ws.zs);
  }
  std::vector<int> label_of_segment;
  isolation::Observation obs =
      MakeObservation(frame.time_s, segments, models_, templates_->chroma, gripper, params_, &label_of_segment);
  obs.markers = std::move(markers);
  if (debug != nullptr) {
    FillDebug(ws.cloud, ws.removed, segments, label_of_segment, plane_heights_m, debug);
  }
  return obs;
}

}  // namespace faultline::perception
