#include "faultline/video/episode_video.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <optional>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "faultline/common/files.h"
#include "faultline/common/input_error.h"
#include "faultline/isolation/isolator.h"
#include "faultline/scoring/timeline.h"
#include "faultline/sim/camera.h"

namespace faultline::video {
namespace {

// MPEG-4 Part 2 ('mp4v'): Debian's OpenCV writes it through FFmpeg's built-in encoder, at
// about a quarter of the CPU time of H.264 ('avc1', libx264, also available) for these
// frames. Players (VLC, mpv, ffplay, OpenCV) read it; browsers need 'avc1'.
const int kFourcc = cv::VideoWriter::fourcc('m', 'p', '4', 'v');

// The overview camera's vertical field of view [deg] and clip planes [m].
constexpr double kOverviewFov_deg = 50.0;
constexpr double kOverviewNear_m = 0.1;
constexpr double kOverviewFar_m = 40.0;
// Margin around the scene's extent that the overview keeps in view [m].
constexpr double kOverviewMargin_m = 0.3;

// The believed base pose is marked in the overview when it is off the truth by more than
// this (a localization error a person can see at the overview's scale) [m], [rad].
constexpr double kPoseMarkDistance_m = 0.02;
constexpr double kPoseMarkYaw_rad = 2.0 * std::numbers::pi / 180.0;
// Radius of the base footprint drawn for the believed pose [m].
constexpr double kBaseRadius_m = 0.3;

const cv::Scalar kDetectionColour(60, 220, 60);   // BGR
const cv::Scalar kSegmentColour(0, 165, 255);
const cv::Scalar kExpectedColour(255, 255, 0);
const cv::Scalar kExpectedHiddenColour(170, 170, 170);
const cv::Scalar kBelievedColour(255, 0, 255);
const cv::Scalar kText(255, 255, 255);
const cv::Scalar kFailureText(90, 90, 255);

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr double kFontScale = 0.45;

// Text with a dark outline, legible on any background; moved left to stay inside `img`.
void Label(cv::Mat* img, const std::string& text, cv::Point at, const cv::Scalar& colour, double scale = kFontScale) {
  int baseline = 0;
  at.x = std::max(0, std::min(at.x, img->cols - 2 - cv::getTextSize(text, kFont, scale, 1, &baseline).width));
  cv::putText(*img, text, at, kFont, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(*img, text, at, kFont, scale, colour, 1, cv::LINE_AA);
}

// `text` cut with "..." to fit `width_px` at kFontScale.
std::string Fit(const std::string& text, int width_px) {
  int baseline = 0;
  if (cv::getTextSize(text, kFont, kFontScale, 1, &baseline).width <= width_px) return text;
  std::string cut = text;
  while (!cut.empty() && cv::getTextSize(cut + "...", kFont, kFontScale, 1, &baseline).width > width_px) cut.pop_back();
  return cut + "...";
}

// Pixel of world point p_W seen by a camera at X_CW with intrinsics k; nullopt behind it.
std::optional<cv::Point> Pixel(const Eigen::Isometry3d& X_CW, const sim::CameraIntrinsics& k, const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d p_C = X_CW * p_W;
  if (p_C.z() <= 1e-6) return std::nullopt;
  const Eigen::Vector2d uv = sim::Project(k, p_C);
  return cv::Point(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
}

// A fixed camera that sees the scene's extent (robot start, objects, table, markers,
// locations) from behind and to the right of the robot's start, looking down at 35 deg.
Eigen::Isometry3d OverviewPose(const sim::Scenario& scenario, double fov_v_deg, double aspect) {
  Eigen::AlignedBox2d box;
  const sim::WorldConfig& w = scenario.world;
  box.extend(Eigen::Vector2d(w.robot.initial_pose.x_m, w.robot.initial_pose.y_m));
  for (const sim::ObjectSpec& o : w.objects) box.extend(o.p_WO.head<2>());
  for (const sim::MarkerSpec& m : w.markers) box.extend(m.center_xy_m);
  for (const auto& [name, pose] : scenario.locations) box.extend(Eigen::Vector2d(pose.x_m, pose.y_m));
  if (w.table) {
    const double half = 0.5 * w.table->size_m.head<2>().norm();
    box.extend(w.table->center_xy_m + Eigen::Vector2d(half, half));
    box.extend(w.table->center_xy_m - Eigen::Vector2d(half, half));
  }
  const Eigen::Vector2d centre = box.center();
  const double radius = 0.5 * box.diagonal().norm() + kOverviewMargin_m;
  const double half_fov = 0.5 * std::min(fov_v_deg, fov_v_deg * aspect) * std::numbers::pi / 180.0;
  // The scene lies flat on the floor, foreshortened by the oblique view: it fits at 0.8 of
  // the distance where its radius fills the half field of view.
  const double distance = 0.8 * radius / std::tan(half_fov);
  const Eigen::Vector3d target(centre.x(), centre.y(), 0.2);
  const Eigen::Vector3d view = Eigen::Vector3d(0.55, 0.45, -0.7).normalized();  // from behind-right, downwards
  const Eigen::Vector3d eye = target - distance * view;
  // OpenCV camera axes: +Z forward, +X right, +Y down.
  const Eigen::Vector3d z = view;
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = x;
  X_WC.linear().col(1) = y;
  X_WC.linear().col(2) = z;
  X_WC.translation() = eye;
  return X_WC;
}

std::string TargetName(const sim::Scenario& scenario, int object) {
  return object < 0 ? std::string("robot") : scenario.world.objects.at(static_cast<std::size_t>(object)).name;
}

std::string FaultLabel(const sim::Scenario& scenario, const sim::FaultSpec& f) {
  return record::FaultModelName(sim::FaultTypeName(f.type), TargetName(scenario, f.target)) + " " + f.mode;
}

// The belief timeline, built tick by tick (scoring::BeliefTimeline).
class TimelineRecorder {
 public:
  void Tick(const testbed::TickView& v) {
    t_.threshold = v.model.params().threshold;
    const double time_s = v.frame.time_s;
    t_.times_s.push_back(time_s);
    for (int i : v.state.active()) {
      if (series_of_.try_emplace(i, static_cast<int>(t_.series.size())).second) {
        t_.series.push_back({v.model.instances()[static_cast<std::size_t>(i)].name,
                             std::vector<double>(t_.times_s.size() - 1, std::numeric_limits<double>::quiet_NaN())});
      }
    }
    for (scoring::TimelineSeries& s : t_.series) s.p_failure.push_back(std::numeric_limits<double>::quiet_NaN());
    for (int i : v.state.active()) {
      t_.series[static_cast<std::size_t>(series_of_.at(i))].p_failure.back() =
          isolation::RunningFailureProbability(v.model, v.state, i);
    }
    if (v.action_index >= 0) {
      if (action_indices_.empty() || action_indices_.back() != v.action_index) {
        t_.actions.push_back({v.action, time_s, time_s, false});
        action_indices_.push_back(v.action_index);
      }
      t_.actions.back().end_s = time_s;
    }
    onset_seen_.resize(v.faults.size(), false);
    for (std::size_t j = 0; j < v.faults.size(); ++j) {
      if (!v.faults[j].started || onset_seen_[j]) continue;
      onset_seen_[j] = true;
      t_.fault_onsets.push_back({v.faults[j].start_s, FaultLabel(v.scenario, v.faults[j].spec)});
    }
  }

  void ActionEnd(int action_index, const testbed::Verdict& verdict, double time_s) {
    if (!action_indices_.empty() && action_indices_.back() == action_index) {
      t_.actions.back().end_s = time_s;
      t_.actions.back().failed = !verdict.success;
    }
    if (!verdict.success) t_.detection = scoring::TimelineMark{time_s, "detected (" + verdict.check + ")"};
  }

  void Isolation(const std::string& label) {
    t_.isolation = scoring::TimelineMark{t_.times_s.empty() ? 0.0 : t_.times_s.back(), label};
  }

  const scoring::BeliefTimeline& timeline() const { return t_; }

 private:
  scoring::BeliefTimeline t_;
  std::map<int, int> series_of_;  // model instance -> index into t_.series
  std::vector<int> action_indices_;  // of t_.actions
  std::vector<bool> onset_seen_;     // per fault record
};

int Even(int n) { return n + (n % 2); }

}  // namespace

struct EpisodeVideo::Impl {
  std::string path;
  std::string tmp;
  VideoLayout layout;
  cv::Rect camera_roi, overview_roi, caption_roi;
  int strip_top = 0;
  cv::Mat canvas;  // the frame being composed, BGR
  cv::VideoWriter writer;
  // The overview renders at the robot camera's size: the process's one OSMesa context
  // keeps its buffers then, where a second size makes every render reallocate them (which
  // measured more than the overview's own drawing); the panel is a reduction of it.
  std::unique_ptr<sim::Camera> overview;  // from the first tick on
  Eigen::Isometry3d X_WV = Eigen::Isometry3d::Identity();  // the overview camera in W
  sim::CameraIntrinsics panel_intrinsics;  // of the overview panel, after the reduction
  sim::RenderScene scene;
  sim::CameraFrame overview_frame;
  cv::Mat overview_bgr;  // full size, before the reduction
  TimelineRecorder timeline;
  // What the caption says.
  std::string step;
  std::string verdict = "no action ended yet";
  std::string detection;  // the failed action's verdict, kept through the diagnostic look
  std::vector<std::string> faults;
  std::string pose_error;
  std::string isolation;
  std::optional<double> pending_time_s;  // the composed top half awaiting its strip
  int frames = 0;
  bool finished = false;

  // At the first tick: the layout for the scenario's camera, the overview camera, the encoder.
  void Start(const testbed::Scenario& scenario) {
    const VideoLayout& l = layout;
    const int cw = scenario.world.camera.width;
    const int ch = scenario.world.camera.height;
    overview = std::make_unique<sim::Camera>(
        sim::CameraParams{cw, ch, kOverviewFov_deg, scenario.world.camera.rate_hz, kOverviewNear_m, kOverviewFar_m});
    X_WV = OverviewPose(scenario, kOverviewFov_deg, static_cast<double>(cw) / static_cast<double>(ch));
    // Pixel centres map as u' + 0.5 = s (u + 0.5) under the reduction by s.
    const double sx = static_cast<double>(l.overview_width) / cw;
    const double sy = static_cast<double>(l.overview_height) / ch;
    const sim::CameraIntrinsics& k = overview->intrinsics();
    panel_intrinsics = {k.fx * sx, k.fy * sy, (k.cx + 0.5) * sx - 0.5, (k.cy + 0.5) * sy - 0.5};
    camera_roi = cv::Rect(0, 0, cw, ch);
    overview_roi = cv::Rect(cw, 0, l.overview_width, l.overview_height);
    caption_roi = cv::Rect(cw, l.overview_height, l.overview_width, l.caption_height);
    strip_top = std::max(ch, l.overview_height + l.caption_height);
    const int width = Even(cw + l.overview_width);
    const int height = Even(strip_top + l.strip_height);
    canvas = cv::Mat(height, width, CV_8UC3, cv::Scalar(30, 30, 30));
    if (!writer.open(tmp, cv::CAP_FFMPEG, kFourcc, scenario.world.camera.rate_hz, canvas.size())) {
      throw InputError(path + ": the video encoder (OpenCV's FFmpeg backend, 'mp4v') cannot write it");
    }
  }

  void DrawCamera(const testbed::TickView& v);
  void DrawOverview(const testbed::TickView& v);
  void DrawCaption();
  void WriteFrame();
};

void EpisodeVideo::Impl::DrawCamera(const testbed::TickView& v) {
  const perception::RgbdFrame& f = v.frame;
  cv::Mat panel = canvas(camera_roi);
  const cv::Mat rgb(f.height, f.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb8.data()));
  cv::cvtColor(rgb, panel, cv::COLOR_RGB2BGR);
  // Perception worked in the believed frame: its points and the expectation project back
  // through the believed camera pose.
  const Eigen::Isometry3d X_CW = (sim::ToIsometry(v.world.base_pose()) * f.X_RC).inverse();
  const sim::CameraIntrinsics k{f.intrinsics.fx, f.intrinsics.fy, f.intrinsics.cx, f.intrinsics.cy};
  const std::size_t detections = v.observation.objects.size();
  std::vector<std::vector<cv::Point>> pixels(detections + v.observation.segments.size());
  for (const perception::LabelledPoint& p : v.debug.cloud) {
    if (p.label < 0 || static_cast<std::size_t>(p.label) >= pixels.size()) continue;
    if (const auto px = Pixel(X_CW, k, p.p_W.cast<double>())) pixels[static_cast<std::size_t>(p.label)].push_back(*px);
  }
  for (std::size_t s = 0; s < pixels.size(); ++s) {
    if (pixels[s].size() < 3) continue;
    std::vector<cv::Point> hull;
    cv::convexHull(pixels[s], hull);
    const bool detected = s < detections;
    const cv::Scalar colour = detected ? kDetectionColour : kSegmentColour;
    cv::polylines(panel, hull, true, colour, 2, cv::LINE_AA);
    const cv::Rect box = cv::boundingRect(hull);
    std::string text = "segment";
    if (detected) {
      const isolation::ObjectPercept& o = v.observation.objects[s];
      text = fmt::format("{} {:.2f}", TargetName(v.scenario, o.object), o.score);
    }
    Label(&panel, text, {box.x, std::max(12, box.y - 4)}, colour);
  }
  for (const isolation::ExpectedObject& e : v.expectation.objects) {
    const auto px = Pixel(X_CW, k, e.p_W);
    if (!px || !camera_roi.contains(*px)) continue;
    const cv::Scalar colour = e.visible ? kExpectedColour : kExpectedHiddenColour;
    cv::drawMarker(panel, *px, colour, cv::MARKER_TILTED_CROSS, 14, 2, cv::LINE_AA);
    Label(&panel, "expect " + TargetName(v.scenario, e.object), *px + cv::Point(8, 24), colour);
  }
  Label(&panel, fmt::format("robot camera   t {:.1f} s   tick {}", f.time_s, v.tick), {8, 18}, kText);
  Label(&panel, "outline: detection (green) / segment (orange)   x: expected (cyan; grey: out of view)",
        {8, camera_roi.height - 8}, kText, 0.4);
}

void EpisodeVideo::Impl::DrawOverview(const testbed::TickView& v) {
  v.world.FillRenderScene(&scene);
  overview->Render(scene, X_WV, &overview_frame);
  cv::Mat panel = canvas(overview_roi);
  const cv::Mat rgb(overview_frame.height, overview_frame.width, CV_8UC3, overview_frame.rgb8.data());
  cv::cvtColor(rgb, overview_bgr, cv::COLOR_RGB2BGR);
  cv::resize(overview_bgr, panel, panel.size(), 0.0, 0.0, cv::INTER_AREA);
  const Eigen::Isometry3d X_CW = X_WV.inverse();
  for (int i = 0; i < v.world.num_objects(); ++i) {
    if (const auto px = Pixel(X_CW, panel_intrinsics, v.world.X_WO(i).translation())) {
      Label(&panel, v.world.object_spec(i).name, *px + cv::Point(6, -6), kText, 0.38);
    }
  }
  const sim::Pose2 truth = v.world.true_base_pose();
  const sim::Pose2 belief = v.world.base_pose();
  const double off_m = std::hypot(belief.x_m - truth.x_m, belief.y_m - truth.y_m);
  const double off_rad = std::abs(std::remainder(belief.yaw_rad - truth.yaw_rad, 2.0 * std::numbers::pi));
  pose_error.clear();
  if (off_m > kPoseMarkDistance_m || off_rad > kPoseMarkYaw_rad) {
    pose_error = fmt::format("believed base {:.2f} m, {:.1f} deg off the truth (magenta)", off_m, off_rad * 180.0 / std::numbers::pi);
    const Eigen::Isometry3d X_WB = sim::ToIsometry(belief, 0.01);
    std::vector<cv::Point> ring;
    constexpr int kSides = 32;
    for (int s = 0; s < kSides; ++s) {
      const double a = 2.0 * std::numbers::pi * s / kSides;
      if (const auto px = Pixel(X_CW, panel_intrinsics, X_WB * Eigen::Vector3d(kBaseRadius_m * std::cos(a), kBaseRadius_m * std::sin(a), 0.0))) {
        ring.push_back(*px);
      }
    }
    if (ring.size() == kSides) cv::polylines(panel, ring, true, kBelievedColour, 2, cv::LINE_AA);
    const auto centre = Pixel(X_CW, panel_intrinsics, X_WB.translation());
    const auto ahead = Pixel(X_CW, panel_intrinsics, X_WB * Eigen::Vector3d(1.6 * kBaseRadius_m, 0.0, 0.0));
    if (centre && ahead) {
      cv::arrowedLine(panel, *centre, *ahead, kBelievedColour, 2, cv::LINE_AA, 0, 0.25);
      Label(&panel, "believed", *centre + cv::Point(8, 16), kBelievedColour);
    }
  }
  Label(&panel, "overview (ground truth)", {8, 18}, kText);
}

void EpisodeVideo::Impl::DrawCaption() {
  cv::Mat panel = canvas(caption_roi);
  panel.setTo(cv::Scalar(45, 45, 45));
  const int width = caption_roi.width - 16;
  int y = 20;
  const auto line = [&](const std::string& text, const cv::Scalar& colour) {
    cv::putText(panel, Fit(text, width), {8, y}, kFont, kFontScale, colour, 1, cv::LINE_AA);
    y += 19;
  };
  line(step, kText);
  line("monitor: " + verdict, kText);
  if (!detection.empty()) line("detected: " + detection, kFailureText);
  std::string started;
  for (const std::string& f : faults) started += (started.empty() ? "" : ", ") + f;
  line("injected: " + (started.empty() ? std::string("no fault started") : started), kText);
  if (!pose_error.empty()) line(pose_error, kBelievedColour);
  if (!isolation.empty()) line(isolation, kText);
}

void EpisodeVideo::Impl::WriteFrame() {
  DrawCaption();
  scoring::DrawTimeline(timeline.timeline(), *pending_time_s, canvas.cols, canvas.rows - strip_top,
                         canvas.ptr<std::uint8_t>(strip_top));
  writer.write(canvas);
  ++frames;
  pending_time_s.reset();
}

EpisodeVideo::EpisodeVideo(const std::string& path, const VideoLayout& layout) : impl_(std::make_unique<Impl>()) {
  if (path == "-") throw InputError("a video cannot go to the standard output ('-'): give a file name");
  common::CheckOutputFile(path);
  impl_->path = path;
  impl_->layout = layout;
  impl_->tmp = common::CreateTemporaryBeside(path);
}

EpisodeVideo::~EpisodeVideo() {
  if (!impl_->finished) {
    impl_->writer.release();
    ::unlink(impl_->tmp.c_str());
  }
}

void EpisodeVideo::OnTick(const testbed::TickView& v) {
  Impl& im = *impl_;
  if (!im.overview) im.Start(v.scenario);
  if (im.pending_time_s) im.WriteFrame();
  im.timeline.Tick(v);
  im.DrawCamera(v);
  im.DrawOverview(v);
  if (v.action_index < 0) {
    im.step = "first look (before the plan)";
  } else if (v.action_index < static_cast<int>(v.scenario.plan.size())) {
    im.step = fmt::format("step {}/{}: {}", v.action_index + 1, v.scenario.plan.size(), v.action);
  } else {
    im.step = "diagnostic look: " + v.action;
  }
  im.faults.clear();
  for (const sim::FaultRecord& f : v.faults) {
    if (f.started) im.faults.push_back(fmt::format("{} at {:.1f} s", FaultLabel(v.scenario, f.spec), f.start_s));
  }
  im.pending_time_s = v.frame.time_s;
}

void EpisodeVideo::OnActionEnd(int action_index, const testbed::Verdict& verdict, double time_s) {
  Impl& im = *impl_;
  im.timeline.ActionEnd(action_index, verdict, time_s);
  const std::string& action = im.timeline.timeline().actions.empty() ? std::string() : im.timeline.timeline().actions.back().name;
  im.verdict = action + (verdict.success ? ": success" : ": failure");
  if (!verdict.success) im.detection = fmt::format("{} [{}] {}", action, verdict.check, verdict.reason);
}

void EpisodeVideo::Finish(const record::EpisodeRecord& record) {
  Impl& im = *impl_;
  if (record.isolation) {
    std::string names;
    const auto it = record.isolation->isolators.find("exact");
    if (it != record.isolation->isolators.end()) {
      for (const record::Candidate& c : it->second) {
        if (c.probability < record.isolation->threshold) continue;
        names += fmt::format("{}{} {:.2f}", names.empty() ? "" : ", ", c.model, c.probability);
      }
    }
    im.isolation = "isolated (exact): " + (names.empty() ? std::string("none") : names);
    im.timeline.Isolation(names.empty() ? "isolated: none" : "isolated: " + names);
  }
  if (!im.overview) throw InputError(im.path + ": the episode had no perception tick, so the video has no frame");
  if (im.pending_time_s) im.WriteFrame();
  im.writer.release();
  common::CommitTemporary(im.tmp, im.path);
  im.finished = true;
}

int EpisodeVideo::frames() const { return impl_->frames; }
int EpisodeVideo::width() const { return impl_->canvas.cols; }
int EpisodeVideo::height() const { return impl_->canvas.rows; }

}  // namespace faultline::video
