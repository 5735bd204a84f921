// Perception on hand-built scenes: geometry, predicates, errors.
#include "faultline/perception/perception.h"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "faultline/sim/camera.h"
#include "faultline/testbed/reference_scenes.h"
#include "faultline/testbed/senses.h"
#include "test_paths.h"

namespace faultline::perception {
namespace {

using testbed::BundledObjectModels;
using testbed::BundledObjects;
using testbed::MakeScene;
using testbed::Placement;
using testbed::ToPerceptionFrame;

class PerceptionTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    camera_ = new sim::Camera(testbed::CameraParamsVga());
    perception_ = new Perception(BundledObjectModels(camera_));
    workspace_ = new PerceptionWorkspace;
  }
  static void TearDownTestSuite() {
    delete workspace_;
    delete perception_;
    delete camera_;
  }

  // Renders the scene (noise off) from the robot at X_WR_true.
  static RgbdFrame See(const sim::RenderScene& scene,
                       const Eigen::Isometry3d& X_WR_true = Eigen::Isometry3d::Identity()) {
    return ToPerceptionFrame(camera_->Render(scene, X_WR_true * testbed::X_RC()), X_WR_true);
  }

  static const isolation::ObjectPercept* Find(const isolation::Observation& obs, int object) {
    for (const auto& o : obs.objects) {
      if (o.object == object) return &o;
    }
    return nullptr;
  }

  static sim::Camera* camera_;
  static Perception* perception_;
  static PerceptionWorkspace* workspace_;  // shared by the tests, as by ticks of an episode
};
sim::Camera* PerceptionTest::camera_ = nullptr;
Perception* PerceptionTest::perception_ = nullptr;
PerceptionWorkspace* PerceptionTest::workspace_ = nullptr;

// An unknown object for clutter: a purple box and a white sphere match no template.
sim::RenderPrimitive Unknown(sim::PrimitiveShape shape, const Eigen::Vector3d& centre,
                             const Eigen::Vector3d& size_m, const Eigen::Vector3f& rgb) {
  sim::RenderPrimitive prim;
  prim.shape = shape;
  prim.size_m = size_m;
  prim.rgb = rgb;
  prim.X_WG.translation() = centre;
  return prim;
}

// Noise off, every object of a cluttered scene comes back, each centre within 1 cm of the
// truth (the requirement; the estimator's own bias is the top-band's side-face sliver,
// about band/height * half-depth ~ 3 mm, plus the pixel stride's sampling, < 1 mm).
TEST_F(PerceptionTest, SegmentationRecoversEveryObjectOfClutteredSceneWithin1cm) {
  const std::vector<Placement> layout = {{0, 0.75, -0.15, 0.3, 0.0},
                                         {1, 0.85, 0.05, 1.1, 0.0},
                                         {2, 1.05, 0.20, 0.0, 0.0},
                                         {3, 1.20, -0.10, 0.0, 0.0}};
  sim::RenderScene scene = MakeScene(layout);
  const Eigen::Vector3d purple_centre(0.95, -0.25, 0.04);
  const Eigen::Vector3d white_centre(1.35, 0.15, 0.035);
  scene.primitives.push_back(Unknown(sim::PrimitiveShape::kBox, purple_centre,
                                     {0.07, 0.04, 0.08}, {0.6f, 0.1f, 0.7f}));
  scene.primitives.push_back(Unknown(sim::PrimitiveShape::kSphere, white_centre,
                                     {0.035, 0, 0}, {0.95f, 0.95f, 0.95f}));
  // Noise off: perception configured for an ideal sensor, so its bands are not widened.
  PerceptionParams ideal;
  ideal.depth_sigma_0_m = 0.0;
  ideal.depth_sigma_quad_per_m = 0.0;
  const Perception perception(BundledObjectModels(camera_), ideal);
  const isolation::Observation obs =
      perception.Perceive(See(scene), Eigen::Isometry3d::Identity(), {}, 1, workspace_);
  ASSERT_EQ(obs.objects.size(), layout.size());
  for (const Placement& p : layout) {
    const auto* o = Find(obs, p.object);
    ASSERT_NE(o, nullptr) << testbed::BundledObjects()[p.object].name;
    EXPECT_LT((o->p_W - p.Centre()).norm(), 0.01) << testbed::BundledObjects()[p.object].name
                                                   << " at " << o->p_W.transpose();
    EXPECT_TRUE(o->clear);
    EXPECT_TRUE(o->onground);
    EXPECT_GT(o->score, 0.9);
  }
  ASSERT_EQ(obs.segments.size(), 2u);
  for (const Eigen::Vector3d& truth : {purple_centre, white_centre}) {
    double best = 1e9;
    for (const auto& s : obs.segments) best = std::min(best, (s.p_W - truth).norm());
    EXPECT_LT(best, 0.01) << "unknown object at " << truth.transpose();
  }
  // The purple box, 8 cm tall, has no bundled object's shape (5 cm boxes, a 10 cm cylinder:
  // at least 2 cm off, beyond the 1.5 cm the height agreement accepts).
  for (const auto& s : obs.segments) {
    if ((s.p_W - purple_centre).norm() < 0.01) {
      EXPECT_TRUE(s.shaped_like.empty()) << s.shaped_like.size();
    }
  }
}

// The converse: a yellow box half the cylinder's height, the part of the yellow cylinder a
// hand's pads would leave in view, is not the cylinder (the height agreement refuses it) but
// has its colour, and no other bundled object's (their chromaticities are more than 0.3
// apart, ten times the 0.03 the agreement accepts: chroma_sigma sqrt(2 ln(1 / 0.75))).
TEST_F(PerceptionTest, PartOfAnObjectIsAnUnmatchedSegmentOfItsColour) {
  constexpr int kYellow = 3;
  sim::RenderScene scene = MakeScene({});
  const Eigen::Vector3d centre(0.8, 0.1, 0.025);
  scene.primitives.push_back(
      Unknown(sim::PrimitiveShape::kBox, centre, {0.05, 0.05, 0.05}, BundledObjects()[kYellow].rgb));
  const isolation::Observation obs =
      perception_->Perceive(See(scene), Eigen::Isometry3d::Identity(), {}, 4, workspace_);
  EXPECT_EQ(Find(obs, kYellow), nullptr);
  ASSERT_EQ(obs.segments.size(), 1u);
  EXPECT_LT((obs.segments[0].p_W - centre).norm(), 0.01);
  EXPECT_EQ(obs.segments[0].coloured_like, std::vector<int>{kYellow});
}

TEST_F(PerceptionTest, StackedBlockCoversTheOneBelow) {
  // green on red; blue beside them.
  const std::vector<Placement> layout = {
      {0, 0.9, 0.0, 0.0, 0.0}, {1, 0.9, 0.0, 0.2, 0.05}, {2, 0.9, 0.2, 0.0, 0.0}};
  const isolation::Observation obs =
      perception_->Perceive(See(MakeScene(layout)), Eigen::Isometry3d::Identity(), {}, 2,
                            workspace_);
  const auto* red = Find(obs, 0);
  const auto* green = Find(obs, 1);
  const auto* blue = Find(obs, 2);
  ASSERT_TRUE(red && green && blue);
  EXPECT_FALSE(red->clear);
  EXPECT_TRUE(red->onground);
  EXPECT_TRUE(green->clear);
  EXPECT_FALSE(green->onground);
  EXPECT_LT((green->p_W - layout[1].Centre()).norm(), 0.01);
  EXPECT_TRUE(blue->clear);
  EXPECT_TRUE(blue->onground);
}

TEST_F(PerceptionTest, TableIsRemovedAndObjectsOnItRestOnASupport) {
  const std::vector<Placement> layout = {{0, testbed::kTableX - 0.1, 0.1, 0.4, testbed::kTableTopZ},
                                         {3, testbed::kTableX - 0.15, -0.15, 0.0, testbed::kTableTopZ},
                                         {2, 0.75, 0.0, 0.0, 0.0}};
  PerceptionDebug debug;
  const isolation::Observation obs = perception_->Perceive(
      See(MakeScene(layout, /*with_table=*/true)), Eigen::Isometry3d::Identity(), {}, 3, workspace_,
      &debug);
  ASSERT_EQ(debug.plane_heights_m.size(), 2u) << "first plane at " << debug.plane_heights_m[0];
  EXPECT_NEAR(debug.plane_heights_m[0], 0.0, 1e-3);
  EXPECT_NEAR(debug.plane_heights_m[1], testbed::kTableTopZ, 1e-3);
  EXPECT_EQ(obs.objects.size(), 3u);
  EXPECT_TRUE(obs.segments.empty()) << obs.segments.size() << " segments, first at "
                                    << (obs.segments.empty() ? Eigen::Vector3d::Zero()
                                                             : obs.segments[0].p_W).transpose();
  for (const Placement& p : layout) {
    const auto* o = Find(obs, p.object);
    ASSERT_NE(o, nullptr);
    EXPECT_LT((o->p_W - p.Centre()).norm(), 0.01);
    EXPECT_TRUE(o->onground);
  }
}

// The colour check: the yellow cylinder painted toward the floor's grey (a vision fault's
// degrade) is not the yellow cylinder any more, on the floor or on the brown table; it stays
// a segment. Without the check (chroma_sigma so wide it never bites) the template's
// normalised cross-correlation alone lets even the fully grey one pass as yellow, which is
// why the check is there.
TEST_F(PerceptionTest, ObjectOfAnotherColourIsASegmentNotTheObject) {
  constexpr int kYellow = 3;
  const Eigen::Vector3f yellow = BundledObjects()[kYellow].rgb;
  const Eigen::Vector3f grey(0.5f, 0.5f, 0.5f);
  PerceptionParams wide;
  wide.chroma_sigma = 100.0;
  Perception colour_blind(BundledObjectModels(camera_), wide);
  for (const bool on_table : {false, true}) {
    const std::vector<Placement> layout = {
        {kYellow, on_table ? testbed::kTableX - 0.1 : 0.8, 0.1, 0.3, on_table ? testbed::kTableTopZ : 0.0}};
    for (const float blend : {0.0f, 0.5f, 1.0f}) {
      sim::RenderScene scene = MakeScene(layout, on_table);
      for (sim::RenderPrimitive& prim : scene.primitives) {
        if (prim.object == kYellow) prim.rgb = (1.0f - blend) * yellow + blend * grey;
      }
      const RgbdFrame frame = See(scene);
      const isolation::Observation obs = perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {}, 3, workspace_);
      const std::string what = std::string(on_table ? "on the table" : "on the floor") + ", blend " + std::to_string(blend);
      if (blend == 0.0f) {
        ASSERT_NE(Find(obs, kYellow), nullptr) << what;
        EXPECT_GT(Find(obs, kYellow)->score, 0.9) << what;
      } else {
        EXPECT_EQ(Find(obs, kYellow), nullptr) << what << ": score " << (Find(obs, kYellow) ? Find(obs, kYellow)->score : 0.0);
        ASSERT_EQ(obs.segments.size(), 1u) << what;
        // Its colour is gone, not its shape: the cylinder's and no box's (5 cm tall).
        EXPECT_EQ(obs.segments[0].shaped_like, std::vector<int>{kYellow}) << what;
        const std::vector<int>& coloured = obs.segments[0].coloured_like;
        EXPECT_EQ(std::find(coloured.begin(), coloured.end(), kYellow), coloured.end()) << what;
      }
      if (blend == 1.0f) {
        PerceptionWorkspace ws;
        EXPECT_NE(Find(colour_blind.Perceive(frame, Eigen::Isometry3d::Identity(), {}, 3, &ws), kYellow), nullptr) << what;
      }
    }
  }
}

// A believed base pose off by 10 cm and 5 deg moves every percept with it, as on a robot.
TEST_F(PerceptionTest, WrongBelievedPoseShiftsPositions) {
  const std::vector<Placement> layout = {{0, 0.9, -0.1, 0.0, 0.0}, {3, 1.1, 0.15, 0.0, 0.0}};
  const RgbdFrame frame = See(MakeScene(layout));
  const Eigen::Isometry3d X_WR_believed =
      Eigen::Translation3d(0.0, 0.1, 0.0) * Eigen::AngleAxisd(0.087, Eigen::Vector3d::UnitZ());
  const isolation::Observation obs = perception_->Perceive(frame, X_WR_believed, {}, 4, workspace_);
  for (const Placement& p : layout) {
    const auto* o = Find(obs, p.object);
    ASSERT_NE(o, nullptr);
    EXPECT_LT((o->p_W - X_WR_believed * p.Centre()).norm(), 0.01);
  }
}

TEST_F(PerceptionTest, GripperSensorsGiveHandemptyHoldingAndTheFingerGap) {
  const RgbdFrame frame = See(MakeScene({}));
  const auto empty = perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {0.1, 0.0, 2, std::nullopt}, 5,
                                           workspace_);
  EXPECT_TRUE(empty.handempty);
  EXPECT_EQ(empty.holding, isolation::kNoObject);
  const auto one_pad = perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {3.0, 0.1, 2, std::nullopt}, 5,
                                             workspace_);
  EXPECT_TRUE(one_pad.handempty);  // a single touching pad is not a grasp
  const auto held = perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {3.0, 2.5, 2, std::nullopt}, 5,
                                          workspace_);
  EXPECT_FALSE(held.handempty);
  EXPECT_EQ(held.holding, 2);
  EXPECT_DOUBLE_EQ(held.grip_force_N, 5.5);
  EXPECT_FALSE(held.finger_gap_m.has_value());  // no encoders reported
  const auto closed = perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {0.0, 0.0, 2, 0.004}, 5,
                                            workspace_);
  ASSERT_TRUE(closed.finger_gap_m.has_value());
  EXPECT_DOUBLE_EQ(*closed.finger_gap_m, 0.004);
}

TEST_F(PerceptionTest, EmptySceneIsAResultNotAnError) {
  RgbdFrame frame = See(MakeScene({}));
  const auto ground_only =
      perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {}, 6, workspace_);
  EXPECT_TRUE(ground_only.objects.empty());
  EXPECT_TRUE(ground_only.segments.empty());
  std::fill(frame.depth_m.begin(), frame.depth_m.end(), 0.f);
  const auto nothing =
      perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {}, 6, workspace_);
  EXPECT_TRUE(nothing.objects.empty());
  EXPECT_TRUE(nothing.segments.empty());
}

TEST_F(PerceptionTest, MalformedFrameIsAnError) {
  const RgbdFrame good = See(MakeScene({}));
  RgbdFrame bad = good;
  bad.depth_m.pop_back();
  EXPECT_THROW(perception_->Perceive(bad, Eigen::Isometry3d::Identity(), {}, 7, workspace_),
               std::invalid_argument);
  bad = good;
  bad.rgb8.resize(10);
  EXPECT_THROW(perception_->Perceive(bad, Eigen::Isometry3d::Identity(), {}, 7, workspace_),
               std::invalid_argument);
  bad = good;
  bad.intrinsics.fx = 0.0;
  EXPECT_THROW(perception_->Perceive(bad, Eigen::Isometry3d::Identity(), {}, 7, workspace_),
               std::invalid_argument);
  bad = good;
  bad.width = 0;
  EXPECT_THROW(perception_->Perceive(bad, Eigen::Isometry3d::Identity(), {}, 7, workspace_),
               std::invalid_argument);
}

TEST_F(PerceptionTest, BadModelIsAnError) {
  std::vector<ObjectModel> models = BundledObjectModels(camera_);
  models[1].size_m.z() = -0.05;
  EXPECT_THROW(Perception{models}, std::invalid_argument);
  models = BundledObjectModels(camera_);
  models[0].appearance.mask.assign(models[0].appearance.mask.size(), 0);
  EXPECT_THROW(Perception{models}, std::invalid_argument);
}

TEST_F(PerceptionTest, SameFrameAndSeedGiveTheSameObservation) {
  const std::vector<Placement> layout = {{0, 0.8, 0.0, 0.2, 0.0}, {2, 1.0, 0.2, 0.9, 0.0}};
  const RgbdFrame frame = See(MakeScene(layout));
  const auto a = perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {}, 8, workspace_);
  const auto b = perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {}, 8, workspace_);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].object, b.objects[i].object);
    EXPECT_EQ(a.objects[i].p_W, b.objects[i].p_W);
    EXPECT_EQ(a.objects[i].score, b.objects[i].score);
  }
}

// Exact equality of every field: a workspace is scratch memory only, so nothing may differ.
void ExpectSameObservation(const isolation::Observation& a, const isolation::Observation& b) {
  EXPECT_EQ(a.time_s, b.time_s);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].object, b.objects[i].object);
    EXPECT_EQ(a.objects[i].p_W, b.objects[i].p_W);
    EXPECT_EQ(a.objects[i].score, b.objects[i].score);
    EXPECT_EQ(a.objects[i].clear, b.objects[i].clear);
    EXPECT_EQ(a.objects[i].onground, b.objects[i].onground);
  }
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    EXPECT_EQ(a.segments[i].p_W, b.segments[i].p_W);
    EXPECT_EQ(a.segments[i].extent_m, b.segments[i].extent_m);
    EXPECT_EQ(a.segments[i].num_points, b.segments[i].num_points);
    EXPECT_EQ(a.segments[i].shaped_like, b.segments[i].shaped_like);
    EXPECT_EQ(a.segments[i].coloured_like, b.segments[i].coloured_like);
  }
  EXPECT_EQ(a.handempty, b.handempty);
  EXPECT_EQ(a.holding, b.holding);
  EXPECT_EQ(a.grip_force_N, b.grip_force_N);
}

void ExpectSameDebug(const PerceptionDebug& a, const PerceptionDebug& b) {
  EXPECT_EQ(a.plane_heights_m, b.plane_heights_m);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    ASSERT_EQ(a.cloud[i].p_W, b.cloud[i].p_W) << "point " << i;
    ASSERT_EQ(a.cloud[i].label, b.cloud[i].label) << "point " << i;
  }
}

// One workspace carried through frames of different size and content (a table scene, whose
// footprint buffer the others do not use, a stack, clutter, nothing at all) gives what a
// fresh workspace gives on each frame.
TEST_F(PerceptionTest, ReusedWorkspaceGivesTheSameObservationAsAFreshOne) {
  std::vector<RgbdFrame> frames = {
      See(MakeScene({{0, testbed::kTableX - 0.1, 0.1, 0.4, testbed::kTableTopZ},
                     {2, 0.75, 0.0, 0.0, 0.0}},
                    /*with_table=*/true)),
      See(MakeScene({{0, 0.9, 0.0, 0.0, 0.0}, {1, 0.9, 0.0, 0.2, 0.05}, {3, 1.1, 0.2, 0.0, 0.0}})),
      See(MakeScene({})),
      See(MakeScene({{0, 0.75, -0.15, 0.3, 0.0}, {1, 0.85, 0.05, 1.1, 0.0},
                     {2, 1.05, 0.20, 0.0, 0.0}, {3, 1.20, -0.10, 0.0, 0.0}}))};
  frames.push_back(frames[0]);
  std::fill(frames[2].depth_m.begin(), frames[2].depth_m.end(), 0.f);
  PerceptionWorkspace reused;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const GripperSensors pads{1.0, 1.0, static_cast<int>(i % 4), 0.05};
    PerceptionDebug debug_reused, debug_fresh;
    const isolation::Observation a = perception_->Perceive(
        frames[i], Eigen::Isometry3d::Identity(), pads, 100 + i, &reused, &debug_reused);
    PerceptionWorkspace fresh;
    const isolation::Observation b = perception_->Perceive(
        frames[i], Eigen::Isometry3d::Identity(), pads, 100 + i, &fresh, &debug_fresh);
    ExpectSameObservation(a, b);
    ExpectSameDebug(debug_reused, debug_fresh);
  }
}

TEST_F(PerceptionTest, NullWorkspaceIsAnError) {
  const RgbdFrame frame = See(MakeScene({}));
  EXPECT_THROW(perception_->Perceive(frame, Eigen::Isometry3d::Identity(), {}, 1, nullptr),
               std::invalid_argument);
}

TEST_F(PerceptionTest, SegmentedCloudIsWrittenAsPcd) {
  PerceptionDebug debug;
  perception_->Perceive(See(MakeScene({{1, 0.9, 0.0, 0.0, 0.0}})), Eigen::Isometry3d::Identity(),
                        {}, 9, workspace_, &debug);
  const std::string path = testing::MakeTempDir("pcd") + "/cloud.pcd";
  SavePcd(path, debug);
  std::ifstream in(path);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first.rfind("# .PCD", 0), 0u) << first;
  EXPECT_THROW(SavePcd("/nonexistent-dir/cloud.pcd", debug), std::runtime_error);
  std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

// The 16-bit depth PNG holds millimetres: read back, every pixel is the rounded depth, and
// 0 where there was no return. PNG is lossless, so the check is exact.
TEST_F(PerceptionTest, DepthPngHoldsMillimetres) {
  RgbdFrame frame = See(MakeScene({{3, 0.9, 0.0, 0.0, 0.0}}));
  frame.depth_m[0] = 0.f;
  const std::string dir = testing::MakeTempDir("png");
  SaveDepthPngMm(dir + "/depth.png", frame);
  SaveRgbPng(dir + "/rgb.png", frame);
  const cv::Mat depth = cv::imread(dir + "/depth.png", cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  ASSERT_EQ(depth.cols, frame.width);
  for (int v = 0; v < frame.height; ++v) {
    for (int u = 0; u < frame.width; ++u) {
      const float z = frame.depth_m[static_cast<std::size_t>(v) * frame.width + u];
      ASSERT_EQ(depth.at<std::uint16_t>(v, u), static_cast<std::uint16_t>(std::lround(1000.0 * z)));
    }
  }
  EXPECT_EQ(depth.at<std::uint16_t>(0, 0), 0);
  const cv::Mat bgr = cv::imread(dir + "/rgb.png", cv::IMREAD_COLOR);
  ASSERT_EQ(bgr.type(), CV_8UC3);
  const std::size_t mid = (static_cast<std::size_t>(frame.height / 2) * frame.width + frame.width / 2);
  EXPECT_EQ(bgr.at<cv::Vec3b>(frame.height / 2, frame.width / 2)[2], frame.rgb8[3 * mid]);
  RgbdFrame bad = frame;
  bad.rgb8.clear();
  EXPECT_THROW(SaveRgbPng(dir + "/bad.png", bad), std::invalid_argument);
  EXPECT_THROW(SaveDepthPngMm("/nonexistent-dir/depth.png", frame), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace faultline::perception
