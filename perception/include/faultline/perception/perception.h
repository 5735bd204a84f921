#pragma once
/// @file
/// Perception: one RGB-D frame plus the gripper's pad forces in, one tick of symbolic
/// predicates (isolation::Observation) out. Knows nothing of the simulator: the same code
/// runs on a real camera's frames.
///
/// Pipeline per tick: depth -> point cloud in the robot's believed world frame; removal of
/// the horizontal support planes (ground, table) by RANSAC, among whose points the map's
/// reference markers are found by colour and size; colour-aware Euclidean
/// clustering of what remains into segments; template matching of each segment's image
/// region against the object templates (scored together with the segment's height and
/// colour against the object model) -> object(o) detections; unmatched segments stay
/// segment(s), each with the objects whose shape it fits; then clear(o), onground(o),
/// handempty and holding(o).
///
/// Camera frame C (OpenCV convention): +Z optical axis forward, +X right, +Y down; pixel
/// (u, v) = (column, row), row 0 at the top, integer coordinates at pixel centres.

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "faultline/isolation/observation.h"

namespace faultline::perception {

/// Pinhole intrinsics in pixels, no distortion.
struct Intrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

/// One RGB-D image as a sensor driver would deliver it.
struct RgbdFrame {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb8;  ///< 8-bit RGB, row-major, top row first (3*w*h bytes)
  std::vector<float> depth_m;      ///< camera Z per pixel [m]; 0 = no return (w*h values)
  Intrinsics intrinsics;
  /// Camera C in the robot base frame R (from the robot's own kinematics). Perception
  /// places the cloud in the world through the *believed* base pose, X_WR_believed * X_RC.
  Eigen::Isometry3d X_RC = Eigen::Isometry3d::Identity();
  double time_s = 0.0;  ///< capture time, copied into the Observation
};

/// An object's appearance as seen by the camera: a tight crop around the object with a
/// mask of the object's pixels.
struct ObjectTemplate {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb8;  ///< 3*w*h bytes, as RgbdFrame::rgb8
  std::vector<std::uint8_t> mask;  ///< w*h bytes, non-zero on the object
};

/// Builds a template from a frame that shows the object alone in front of nothing (depth 0
/// everywhere else): crop to the pixels with a depth return. Throws std::invalid_argument if
/// the frame is malformed or shows nothing.
ObjectTemplate TemplateFromFrame(const RgbdFrame& frame);

enum class ObjectShape { kBox, kCylinder, kSphere };

/// What perception knows about a scenario object.
struct ObjectModel {
  std::string name;
  ObjectShape shape = ObjectShape::kBox;
  /// The upright object's extent along its own x, y, z, as sim::ObjectSpec::size_m: kBox:
  /// side lengths; kCylinder: (diameter, diameter, height); kSphere: (diameter, diameter,
  /// diameter). Perception reads the height, z. [m]
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  ObjectTemplate appearance;
};

/// A reference marker of the robot's map: a flat disc of one colour on the floor (a
/// fiducial taped to a lab floor), known to the robot with its map position.
struct MarkerModel {
  std::string name;
  Eigen::Vector2d center_xy_m = Eigen::Vector2d::Zero();  ///< in the map (world frame) [m]
  double diameter_m = 0.0;
  /// The marker as the camera renders it (as ObjectModel::appearance): perception takes its
  /// colour from the mask's pixels.
  ObjectTemplate appearance;
};

/// The gripper's sensors: the pressure pads' normal force on each finger, and the finger
/// joints' encoders.
struct GripperSensors {
  double left_N = 0.0;
  double right_N = 0.0;
  /// The object the last grasp was commanded on: pressure says *that* something is held,
  /// the grasp command says *what* (as on the paper's robot).
  int grasp_object = isolation::kNoObject;
  /// Distance between the pads from the encoders [m] (isolation::Observation::finger_gap_m);
  /// nullopt: no encoders.
  std::optional<double> finger_gap_m;
};

/// Tuning of the pipeline, every number it uses; the defaults suit a VGA structured-light
/// camera 0.5-2.5 m from tabletop-sized objects. Plain data: a loader in the layer above
/// fills it, Perception's constructor validates it.
struct PerceptionParams {
  // Depth -> cloud.
  int pixel_stride = 2;      ///< use every n-th pixel in u and v [px]
  double max_range_m = 3.5;  ///< ignore returns with depth beyond this (noise grows as z^2) [m]
  /// Expected axial depth noise of the sensor, sigma(z) = depth_sigma_0_m +
  /// depth_sigma_quad_per_m * z^2 (its data sheet; a Kinect-class default). Widens the
  /// support-plane band by plane_band_sigmas and the top-face band by top_band_sigmas
  /// sigma(z) so noisy ground does not leak into segments; set both to 0 for an ideal
  /// sensor. [m], [1/m]
  double depth_sigma_0_m = 0.0005;
  double depth_sigma_quad_per_m = 0.0019;

  // Support planes (ground, table) by RANSAC.
  double plane_distance_m = 0.012;  ///< RANSAC inlier band of a support plane (half-width) [m]
  /// The plane's inlier band over the whole cloud is plane_distance_m plus this many
  /// sigma(z) of each point; a segment rests on the plane when its bottom lies in the same
  /// band (sigma averaged over the segment), or up to plane_distance_m above it. [-]
  double plane_band_sigmas = 2.0;
  double plane_max_tilt_deg = 5.0;   ///< support planes are horizontal within this [deg]
  int plane_iterations = 200;        ///< RANSAC iterations per plane
  int ransac_sample_points = 4000;   ///< RANSAC runs on an even subsample of this size
  double min_plane_fraction = 0.03;  ///< a support plane holds at least this cloud fraction
  int max_planes = 2;                ///< ground and one table
  /// A raised support (table) has a body below its top: points below the top's footprint,
  /// rasterised on a grid of this cell size, belong to the support. [m]
  double footprint_cell_m = 0.02;
  int footprint_rim_cells = 1;  ///< the footprint grows by this many cells for the rim

  // Segments: colour-aware Euclidean clustering of what the planes leave.
  double cluster_tolerance_m = 0.015;  ///< neighbour distance within one segment [m]
  /// Max chromaticity difference within one segment, on (r, g) / (r + g + b + 1) of 8-bit
  /// colours [-].
  double chroma_tolerance = 0.08;
  int min_segment_points = 25;  ///< smaller clusters are noise
  /// Larger clusters are dropped (as noise); the default sets no limit.
  int max_segment_points = std::numeric_limits<int>::max();
  /// A segment's top is this quantile of its points' z (the maximum is inflated by noise).
  double top_percentile = 0.9;
  /// Points within this band below the top, plus top_band_sigmas mean sigma(z), form the
  /// top face, whose mean gives the segment's x, y centre and top height. [m]
  double top_band_m = 0.006;
  double top_band_sigmas = 2.0;  ///< see top_band_m [-]
  /// A segment's bottom is this quantile of its points' z (robust to the odd noisy point
  /// below the object).
  double bottom_percentile = 0.02;

  // Detection: template score times height agreement times colour agreement.
  double height_sigma_m = 0.02;  ///< tolerance of the height check against a model [m]
  /// Tolerance of the colour check: the distance between the segment's mean chromaticity
  /// and the template's (Chroma's units, as chroma_tolerance). The template's normalised
  /// cross-correlation alone hardly tells colours apart (a grey patch correlates 0.86 with
  /// a yellow one); chromaticity does, and is the same on every face of a matte object
  /// whatever its lighting (to 0.005 on 8-bit colours at this renderer's darkest face).
  /// Half of chroma_tolerance: a colour step the segmentation still joins into one segment
  /// is two sigmas off. [-]
  double chroma_sigma = 0.04;
  /// Matching is skipped unless the resized template mask covers at least this fraction of
  /// the segment's pixels (less overlap says nothing about the object's shape). [-]
  double min_template_overlap = 0.5;
  double min_match_score = 0.75;  ///< detection threshold on the combined score, in [0, 1]

  // Yaw of a detected box: the rotation of a rectangle whose robust extents over the
  /// segment's points (x, y) are smallest in perimeter. The camera sees a box's top face
  /// whole and its near side faces on the footprint's edges, so the footprint is the box's.
  /// A rectangle's perimeter repeats every quarter turn, so the fit is a yaw modulo a
  /// quarter turn. The extents along each axis run from this quantile to 1 minus it of
  /// the points' coordinates (noise spreads a few points beyond the edges). [-]
  double yaw_extent_quantile = 0.02;
  /// The fit is kept only when both extents match the model's sides (either way round)
  /// within this: a box cut by the image border or hidden in part gives the rotation of
  /// what is seen, not the box's. [m]
  double yaw_size_tolerance_m = 0.01;
  /// ... and when the perimeter an eighth of a turn away is at least this many times the
  /// best (sqrt(2) for a noise-free rectangle, 1 for a circle): the fit is decisive. [-]
  double yaw_min_contrast = 1.15;

  // Reference markers (MarkerModel): the floor plane's points of a marker's colour,
  // clustered; a cluster as wide as the marker both ways is the whole marker.
  /// A floor point is of a marker's colour within this chromaticity distance of the
  /// marker's (PerceptionParams::chroma_tolerance's measure). [-]
  double marker_chroma_tolerance = 0.05;
  /// A cluster is the whole marker when its robust extents along x and y (from
  /// yaw_extent_quantile to 1 minus it) are both within this of the diameter: a marker cut
  /// by the image border or the robot's links is narrower. Wide enough for the floor's
  /// point spacing far away (about 3 cm at 2.5 m with pixel_stride 2). [m]
  double marker_size_tolerance_m = 0.04;
  /// Neighbour distance within one marker's cluster: above the floor's point spacing at
  /// the far end of the range. [m]
  double marker_cluster_m = 0.05;

  // Predicates.
  /// clear(o) fails when another segment, reaching higher than o, has its bottom at most
  /// this far below o's top (and its centre within o's footprint). [m]
  double stack_contact_m = 0.024;
  /// handempty fails (holding(o) holds) when both pads read at least this force. [N]
  double contact_force_N = 0.5;

  /// Throws std::invalid_argument naming the first impossible field and its value
  /// (non-finite or out-of-range numbers, negative tolerances, min > max, quantiles and
  /// fractions outside [0, 1]).
  void Validate() const;
};

/// A point of the segmented cloud, for debugging output.
struct LabelledPoint {
  Eigen::Vector3f p_W = Eigen::Vector3f::Zero();  ///< believed world frame [m]
  std::uint8_t r = 0, g = 0, b = 0;
  /// kPlaneLabel for support-plane points, kNoiseLabel for points in too small clusters,
  /// else the segment index (detections first, in Observation::objects order, then
  /// Observation::segments).
  int label = 0;
};
inline constexpr int kPlaneLabel = -1;
inline constexpr int kNoiseLabel = -2;

/// Everything behind one Observation, for debugging output.
struct PerceptionDebug {
  std::vector<LabelledPoint> cloud;
  std::vector<double> plane_heights_m;  ///< removed support planes, lowest first
};

/// Writes `debug.cloud` as a binary PCD file of PointXYZRGBL points (labels as unsigned:
/// planes and noise become 2^32-1 and 2^32-2). Throws std::runtime_error naming `path` if
/// it cannot be written.
void SavePcd(const std::string& path, const PerceptionDebug& debug);

/// Writes the frame's colour as an 8-bit RGB PNG. Throws std::invalid_argument on a
/// malformed frame, std::runtime_error naming `path` if it cannot be written.
void SaveRgbPng(const std::string& path, const RgbdFrame& frame);

/// Writes the frame's depth as a 16-bit grey PNG in millimetres, rounded; 0 = no reading
/// (also depths beyond 65.535 m, which a 16-bit millimetre image cannot hold). Errors as
/// SaveRgbPng.
void SaveDepthPngMm(const std::string& path, const RgbdFrame& frame);

/// Scratch memory of Perception::Perceive: the frame's cloud and the stages' buffers,
/// reused tick after tick (a VGA cloud is megabytes, and fresh allocations of that size come
/// from mmap, whose page faults cost more than the maths). Create one per loop that
/// perceives and pass it to every call (concurrent calls need one each); it carries nothing
/// from one call's result into the next, so any workspace gives the same Observation.
class PerceptionWorkspace {
 public:
  PerceptionWorkspace();
  ~PerceptionWorkspace();
  PerceptionWorkspace(const PerceptionWorkspace&) = delete;
  PerceptionWorkspace& operator=(const PerceptionWorkspace&) = delete;
  PerceptionWorkspace(PerceptionWorkspace&&) = delete;
  PerceptionWorkspace& operator=(PerceptionWorkspace&&) = delete;

 private:
  friend class Perception;
  struct Impl;  // PCL and OpenCV buffers, defined in perception.cc
  std::unique_ptr<Impl> impl_;
};

/// The perception pipeline for one scenario's objects (immutable once built).
class Perception {
 public:
  /// Validates the models (finite positive sizes, non-empty well-formed templates), the
  /// markers (finite positions, positive diameters, a colour at least twice
  /// marker_chroma_tolerance from grey and from every object's, which would otherwise leak
  /// into it where the object meets the floor) and the params (PerceptionParams::Validate);
  /// throws std::invalid_argument naming the bad object, marker or field. Switches OpenCV
  /// to single-threaded operation (a process-wide setting): perception stays deterministic
  /// and takes one core per worker.
  ///
  /// Markers of one colour are told apart by the map: a marker seen is the one of its
  /// colour nearest to where the robot believes it sees it, so a pose error up to half the
  /// spacing of same-coloured markers is measured correctly.
  Perception(std::vector<ObjectModel> models, const PerceptionParams& params = {},
             std::vector<MarkerModel> markers = {});
  ~Perception();
  Perception(const Perception&) = delete;
  Perception& operator=(const Perception&) = delete;

  /// One tick. `X_WR_believed` is where the robot believes its base is; positions in the
  /// result are in that believed world frame. `seed` seeds RANSAC (derive it from the
  /// episode seed and tick). `workspace` is the caller's scratch memory (not null).
  /// `debug`, if given, receives the segmented cloud. Throws std::invalid_argument on a
  /// malformed frame (sizes, intrinsics) or a null workspace; an empty scene is an
  /// Observation without objects or segments.
  isolation::Observation Perceive(const RgbdFrame& frame, const Eigen::Isometry3d& X_WR_believed,
                                  const GripperSensors& gripper, std::uint64_t seed,
                                  PerceptionWorkspace* workspace,
                                  PerceptionDebug* debug = nullptr) const;

  const std::vector<ObjectModel>& models() const { return models_; }
  const std::vector<MarkerModel>& markers() const { return markers_; }
  const PerceptionParams& params() const { return params_; }

 private:
  struct Templates;  // OpenCV images of the models, prepared once
  std::vector<ObjectModel> models_;
  std::vector<MarkerModel> markers_;
  std::vector<Eigen::Vector2f> marker_chroma_;  // each marker's colour, from its appearance
  PerceptionParams params_;
  std::unique_ptr<Templates> templates_;
};

}  // namespace faultline::perception
