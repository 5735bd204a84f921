// Reference markers: flat discs on the floor found among the floor plane's points by colour
// and size, and told apart by the map.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "faultline/perception/perception.h"
#include "faultline/sim/camera.h"
#include "faultline/sim/world.h"
#include "faultline/testbed/reference_scenes.h"
#include "faultline/testbed/senses.h"

namespace faultline::perception {
namespace {

using testbed::MakeScene;
using testbed::Placement;

const Eigen::Vector3f kMagenta(0.8f, 0.1f, 0.8f);
const Eigen::Vector3f kCyan(0.1f, 0.75f, 0.8f);

sim::MarkerSpec Marker(const char* name, double x, double y, const Eigen::Vector3f& rgb, double diameter = 0.25) {
  sim::MarkerSpec m;
  m.name = name;
  m.center_xy_m = Eigen::Vector2d(x, y);
  m.diameter_m = diameter;
  m.rgb = rgb;
  return m;
}

class MarkersTest : public ::testing::Test {
 protected:
  MarkersTest() : camera_(testbed::CameraParamsVga()) {}

  std::vector<MarkerModel> Models(const std::vector<sim::MarkerSpec>& specs) {
    std::vector<MarkerModel> out;
    for (const sim::MarkerSpec& s : specs) out.push_back(testbed::MapMarkerModel(s, &camera_, testbed::X_RC()));
    return out;
  }

  // Renders the objects of `layout` and the markers of `drawn` (noise off) from the robot at
  // the origin, and perceives through `X_WR_believed` with the map `map`.
  isolation::Observation Look(const std::vector<Placement>& layout, const std::vector<sim::MarkerSpec>& drawn,
                              const std::vector<sim::MarkerSpec>& map,
                              const Eigen::Isometry3d& X_WR_believed = Eigen::Isometry3d::Identity()) {
    sim::RenderScene scene = MakeScene(layout);
    for (const sim::MarkerSpec& m : drawn) scene.primitives.push_back(sim::MarkerPrimitive(m));
    const Perception perception(testbed::BundledObjectModels(&camera_), {}, Models(map));
    const RgbdFrame frame =
        testbed::ToPerceptionFrame(camera_.Render(scene, testbed::X_RC()), Eigen::Isometry3d::Identity());
    return perception.Perceive(frame, X_WR_believed, {}, 1, &workspace_);
  }

  sim::Camera camera_;
  PerceptionWorkspace workspace_;
};

// Noise off, each marker's centre comes back within 1 cm of its map position: the midpoint
// of the robust extents is unbiased for a disc (the quantiles cut both sides alike), and
// the floor's point spacing, at most 3 cm 2.5 m away with stride 2, moves it by a fraction
// of one spacing. The objects in view are unaffected and are no markers.
TEST_F(MarkersTest, EachMarkerIsFoundAtItsMapPositionWithin1cm) {
  const std::vector<sim::MarkerSpec> map = {Marker("near", 1.0, 0.35, kMagenta), Marker("far", 2.2, -0.5, kCyan)};
  const isolation::Observation obs = Look({{0, 0.9, -0.1, 0.0, 0.0}, {3, 1.1, 0.15, 0.0, 0.0}}, map, map);
  ASSERT_EQ(obs.markers.size(), 2u);
  for (const isolation::MarkerPercept& m : obs.markers) {
    EXPECT_LT((m.p_W.head<2>() - map[static_cast<std::size_t>(m.marker)].center_xy_m).norm(), 0.01)
        << map[static_cast<std::size_t>(m.marker)].name;
  }
  EXPECT_EQ(obs.objects.size(), 2u);
  EXPECT_TRUE(obs.segments.empty());
}

// A believed pose off by 10 cm and 5 deg moves each marker seen as it moves the objects: the
// offset from the map is what the monitor's pose check reads.
TEST_F(MarkersTest, WrongBelievedPoseShowsAsAnOffsetFromTheMap) {
  const std::vector<sim::MarkerSpec> map = {Marker("near", 1.0, 0.35, kMagenta), Marker("far", 2.2, -0.5, kCyan)};
  const Eigen::Isometry3d X_WR_believed =
      Eigen::Translation3d(0.0, 0.1, 0.0) * Eigen::AngleAxisd(0.087, Eigen::Vector3d::UnitZ());
  const isolation::Observation obs = Look({}, map, map, X_WR_believed);
  ASSERT_EQ(obs.markers.size(), 2u);
  for (const isolation::MarkerPercept& m : obs.markers) {
    const Eigen::Vector2d& c = map[static_cast<std::size_t>(m.marker)].center_xy_m;
    const Eigen::Vector3d expected = X_WR_believed * Eigen::Vector3d(c.x(), c.y(), 0.0);
    EXPECT_LT((m.p_W.head<2>() - expected.head<2>()).norm(), 0.01);
    EXPECT_GT((m.p_W.head<2>() - c).norm(), 0.1);
  }
}

// A marker the image border cuts is narrower than the map's: no measurement rather than a
// biased one. One hidden in its middle by a block keeps its rim and is found.
TEST_F(MarkersTest, CutMarkerIsNotReportedOneUnderABlockIs) {
  // The view's left edge at 1.2 m ahead is about 1.1 m to the left (half-width 0.52 (x + 1)).
  const std::vector<sim::MarkerSpec> map = {Marker("cut", 1.2, 1.15, kMagenta), Marker("under", 1.3, -0.2, kCyan)};
  const isolation::Observation obs = Look({{0, 1.3, -0.2, 0.3, 0.0}}, map, map);
  ASSERT_EQ(obs.markers.size(), 1u);
  EXPECT_EQ(obs.markers[0].marker, 1);
  EXPECT_LT((obs.markers[0].p_W.head<2>() - map[1].center_xy_m).norm(), 0.02);
}

// Two markers of one colour: each seen is the one nearest to it in the map; a marker of the
// map not drawn is not reported.
TEST_F(MarkersTest, SameColouredMarkersAreToldApartByTheMap) {
  const std::vector<sim::MarkerSpec> map = {Marker("a", 1.0, 0.4, kMagenta), Marker("b", 1.6, -0.5, kMagenta),
                                            Marker("missing", 2.0, 0.0, kCyan)};
  const isolation::Observation obs = Look({}, {map[0], map[1]}, map);
  ASSERT_EQ(obs.markers.size(), 2u);
  EXPECT_EQ(obs.markers[0].marker, 0);
  EXPECT_EQ(obs.markers[1].marker, 1);
}

TEST_F(MarkersTest, MarkerOfObjectColourOrGreyIsAnError) {
  const auto models = testbed::BundledObjectModels(&camera_);
  EXPECT_THROW(Perception(models, {}, Models({Marker("grey", 1.0, 0.0, Eigen::Vector3f(0.5f, 0.5f, 0.5f))})),
               std::invalid_argument);
  EXPECT_THROW(Perception(models, {}, Models({Marker("red", 1.0, 0.0, Eigen::Vector3f(0.9f, 0.1f, 0.1f))})),
               std::invalid_argument);
  std::vector<MarkerModel> flat = Models({Marker("flat", 1.0, 0.0, kMagenta)});
  flat[0].diameter_m = 0.0;
  EXPECT_THROW(Perception(models, {}, flat), std::invalid_argument);
  EXPECT_NO_THROW(Perception(models, {}, Models({Marker("ok", 1.0, 0.0, kMagenta)})));
}

}  // namespace
}  // namespace faultline::perception
