// The OSMesa camera against analytic geometry.
#include "faultline/sim/camera.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

namespace faultline::sim {
namespace {

// A camera at the origin of W looking along +Z of W (X_WC = identity) unless moved.
CameraParams SmallParams(int width, int height) {
  CameraParams params;
  params.width = width;
  params.height = height;
  params.fov_deg = 58.0;
  return params;
}

RenderPrimitive Box(const Eigen::Isometry3d& X_WG, const Eigen::Vector3d& size_m,
                    const Eigen::Vector3f& rgb) {
  RenderPrimitive box;
  box.shape = PrimitiveShape::kBox;
  box.X_WG = X_WG;
  box.size_m = size_m;
  box.rgb = rgb;
  return box;
}

// Ray through the centre of pixel (u, v) against an oriented box (slab method), in C.
// Returns the camera Z of the first hit and the index of the hit face (axis * 2 + side).
struct Hit {
  double z_m;
  int face;
};
std::optional<Hit> RayBox(const CameraIntrinsics& k, int u, int v, const Eigen::Isometry3d& X_CG,
                          const Eigen::Vector3d& size_m) {
  const Eigen::Vector3d dir_C((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);  // z component 1
  const Eigen::Isometry3d X_GC = X_CG.inverse();
  const Eigen::Vector3d o = X_GC.translation();
  const Eigen::Vector3d d = X_GC.linear() * dir_C;
  double t_near = -std::numeric_limits<double>::infinity();
  double t_far = std::numeric_limits<double>::infinity();
  int face = -1;
  for (int a = 0; a < 3; ++a) {
    const double h = 0.5 * size_m[a];
    if (std::abs(d[a]) < 1e-15) {
      if (std::abs(o[a]) > h) return std::nullopt;
      continue;
    }
    double t0 = (-h - o[a]) / d[a], t1 = (h - o[a]) / d[a];
    int f0 = 2 * a, f1 = 2 * a + 1;
    if (t0 > t1) std::swap(t0, t1), std::swap(f0, f1);
    if (t0 > t_near) t_near = t0, face = f0;
    t_far = std::min(t_far, t1);
  }
  if (t_near > t_far || t_near <= 0.0) return std::nullopt;
  return Hit{t_near, face};  // dir_C has unit z, so the ray parameter is the camera Z
}

TEST(Intrinsics, FollowFromSizeAndVerticalFieldOfView) {
  const CameraIntrinsics k = IntrinsicsFromParams(SmallParams(640, 480));
  EXPECT_NEAR(k.fy, 240.0 / std::tan(29.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_DOUBLE_EQ(k.fx, k.fy);
  EXPECT_DOUBLE_EQ(k.cx, 319.5);
  EXPECT_DOUBLE_EQ(k.cy, 239.5);
}

// Hand-computed: u = 500 * 0.2 / 2 + 319.5 = 369.5, v = 400 * -0.1 / 2 + 239.5 = 219.5
// (every intermediate rounds to the integer it is meant to be, so within 4 ulps).
TEST(Project, FollowsThePinholeModel) {
  const CameraIntrinsics k{500.0, 400.0, 319.5, 239.5};
  const Eigen::Vector2d uv = Project(k, Eigen::Vector3d(0.2, -0.1, 2.0));
  EXPECT_DOUBLE_EQ(uv.x(), 369.5);
  EXPECT_DOUBLE_EQ(uv.y(), 219.5);
  // The optical axis meets the image at the principal point, at any depth.
  EXPECT_EQ(Project(k, Eigen::Vector3d(0.0, 0.0, 0.7)), Eigen::Vector2d(319.5, 239.5));
}

TEST(Camera, RejectsBadParams) {
  CameraParams p = SmallParams(0, 480);
  EXPECT_THROW(Camera{p}, std::invalid_argument);
  p = SmallParams(64, 48);
  p.fov_deg = 0.0;
  EXPECT_THROW(Camera{p}, std::invalid_argument);
  p = SmallParams(64, 48);
  p.near_m = 2.0;
  p.far_m = 1.0;
  EXPECT_THROW(Camera{p}, std::invalid_argument);
}

TEST(Camera, RejectsMalformedPrimitive) {
  Camera camera(SmallParams(64, 48));
  RenderScene scene;
  scene.primitives.push_back(
      Box(Eigen::Isometry3d::Identity(), {-1.0, 1.0, 1.0}, {1.f, 1.f, 1.f}));
  EXPECT_THROW(camera.Render(scene, Eigen::Isometry3d::Identity()), std::invalid_argument);
  RenderPrimitive mesh;
  mesh.shape = PrimitiveShape::kMesh;
  mesh.size_m = Eigen::Vector3d::Ones();
  mesh.mesh_vertices.resize(4);
  scene.primitives = {mesh};
  EXPECT_THROW(camera.Render(scene, Eigen::Isometry3d::Identity()), std::invalid_argument);
}

// The Camera's scratch (tessellation, colour and depth buffers) keeps nothing of one frame
// in the next: a scene rendered again after another one comes out the same.
TEST(Camera, RenderingAnotherSceneInBetweenChangesNothing) {
  Camera camera(SmallParams(64, 48));
  RenderScene a, b;
  a.primitives.push_back(Box(Eigen::Isometry3d(Eigen::Translation3d(0.1, 0.0, 1.0)), {0.3, 0.2, 0.2},
                             {0.9f, 0.1f, 0.1f}));
  RenderPrimitive sphere;
  sphere.shape = PrimitiveShape::kSphere;
  sphere.size_m = {0.2, 0.0, 0.0};
  sphere.X_WG.translation() = Eigen::Vector3d(-0.1, 0.05, 0.8);
  b.primitives = {sphere, a.primitives.front()};
  const CameraFrame first = camera.Render(a, Eigen::Isometry3d::Identity());
  const CameraFrame other = camera.Render(b, Eigen::Isometry3d::Identity());
  const CameraFrame again = camera.Render(a, Eigen::Isometry3d::Identity());
  EXPECT_NE(other.depth_m, first.depth_m);
  EXPECT_EQ(again.depth_m, first.depth_m);
  EXPECT_EQ(again.rgb8, first.rgb8);
}

TEST(Camera, RasterisesOnTheCallingThreadAndNamesRenderer) {
  Camera camera(SmallParams(32, 24));
  ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");  // unless the environment set it
  EXPECT_FALSE(Camera::RendererName().empty());
  EXPECT_NE(Camera::RendererName(), "unknown");
}

// A rotated box at a known pose; at pixels well inside one face, the rendered depth is the
// ray-plane intersection. Tolerance: the 24-bit window depth d = f/(f-n) (1 - n/z) is
// quantised in steps of 1/(2^24-1), and dz/dd = z^2 (f-n) / (n f), so one step is
// z^2 (f-n) / (n f (2^24-1)) (2.4 um at z = 1.4 m, n = 0.05, f = 10); the rasteriser rounds
// the interpolated d to the nearest step (half a step) and evaluates the plane equation in
// single precision, whose error on d near 1 is about one step again; the result is stored
// as a float (relative 2^-24). Two steps plus the float rounding bound all of it.
TEST(Camera, DepthEqualsRayPlaneIntersection) {
  const CameraParams params = SmallParams(640, 480);
  Camera camera(params);
  const Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d X_WG =
      Eigen::Translation3d(0.05, -0.03, 1.4) *
      Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.3, 1.0, 0.2).normalized());
  const Eigen::Vector3d size(0.4, 0.3, 0.25);
  RenderScene scene;
  scene.primitives.push_back(Box(X_WG, size, {0.8f, 0.2f, 0.2f}));
  const CameraFrame frame = camera.Render(scene, X_WC);
  ASSERT_EQ(frame.depth_m.size(), 640u * 480u);

  const double n = params.near_m, f = params.far_m;
  int checked = 0;
  double worst_in_steps = 0.0;
  for (int v = 4; v < 480; v += 4) {
    for (int u = 4; u < 640; u += 4) {
      const auto hit = RayBox(frame.intrinsics, u, v, X_WC.inverse() * X_WG, size);
      if (!hit) continue;
      // Only pixels whose 5x5 neighbourhood sees the same face: no silhouette or crease.
      bool interior = true;
      for (int dv = -2; dv <= 2 && interior; ++dv) {
        for (int du = -2; du <= 2 && interior; ++du) {
          const auto h = RayBox(frame.intrinsics, u + du, v + dv, X_WC.inverse() * X_WG, size);
          interior = h && h->face == hit->face;
        }
      }
      if (!interior) continue;
      const double z = hit->z_m;
      const double step = z * z * (f - n) / (n * f * 16777215.0);
      const double tol = 2.0 * step + z * 0x1.0p-24;
      const double rendered = frame.depth_m[static_cast<std::size_t>(v) * 640 + u];
      EXPECT_NEAR(rendered, z, tol) << "pixel (" << u << ", " << v << ")";
      worst_in_steps = std::max(worst_in_steps, std::abs(rendered - z) / step);
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  RecordProperty("worst_error_in_depth_steps", std::to_string(worst_in_steps));
  std::cout << "checked " << checked << " pixels, worst error " << worst_in_steps
            << " depth-buffer steps\n";
}

TEST(Camera, NothingBeforeTheFarPlaneReadsZero) {
  CameraParams params = SmallParams(64, 48);
  params.far_m = 3.0;
  Camera camera(params);
  RenderScene scene;
  scene.primitives.push_back(Box(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 5.0)),
                                 {10.0, 10.0, 0.1}, {1.f, 1.f, 1.f}));
  const CameraFrame frame = camera.Render(scene, Eigen::Isometry3d::Identity());
  for (const float z : frame.depth_m) ASSERT_EQ(z, 0.f);
}

// OpenCV convention: a box up and to the right of the optical axis (-Y, +X in C) lands in
// the top-right of the image, with its colour; shading keeps the colour's direction.
TEST(Camera, ImageAxesFollowOpenCvConvention) {
  Camera camera(SmallParams(160, 120));
  // Camera 2 m above the world origin looking down: C's +Z is W's -Z.
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).matrix();
  X_WC.translation() = Eigen::Vector3d(0, 0, 2.0);
  const Eigen::Vector3d p_C(0.4, -0.3, 1.5);  // right and up in the image
  RenderScene scene;
  scene.primitives.push_back(Box(Eigen::Isometry3d(Eigen::Translation3d(X_WC * p_C)),
                                 {0.1, 0.1, 0.1}, {0.1f, 0.9f, 0.1f}));
  const CameraFrame frame = camera.Render(scene, X_WC);
  const auto& k = frame.intrinsics;
  // Projection of the box's near-face centre (0.05 m closer to the camera).
  const int u = static_cast<int>(std::lround(k.fx * p_C.x() / (p_C.z() - 0.05) + k.cx));
  const int v = static_cast<int>(std::lround(k.fy * p_C.y() / (p_C.z() - 0.05) + k.cy));
  const std::size_t i = static_cast<std::size_t>(v) * frame.width + u;
  EXPECT_GT(u, 80);
  EXPECT_LT(v, 60);
  EXPECT_NEAR(frame.depth_m[i], p_C.z() - 0.05, 1e-4);
  EXPECT_GT(frame.rgb8[3 * i + 1], 3 * frame.rgb8[3 * i]);
  EXPECT_GT(frame.rgb8[3 * i + 1], 3 * frame.rgb8[3 * i + 2]);
  EXPECT_EQ(frame.depth_m[0], 0.f);  // top-left corner sees nothing
}

TEST(Camera, CylinderTopAndSphereDepthMatchGeometry) {
  Camera camera(SmallParams(320, 240));
  RenderPrimitive cylinder;
  cylinder.shape = PrimitiveShape::kCylinder;
  cylinder.size_m = {0.1, 0.1, 0.3};  // axis along G's z, which faces the camera
  cylinder.X_WG.translation() = Eigen::Vector3d(-0.2, 0.0, 1.15);
  RenderPrimitive sphere;
  sphere.shape = PrimitiveShape::kSphere;
  sphere.size_m = {0.1, 0.0, 0.0};
  sphere.X_WG.translation() = Eigen::Vector3d(0.2, 0.0, 1.0);
  RenderScene scene;
  scene.primitives = {cylinder, sphere};
  const CameraFrame frame = camera.Render(scene, Eigen::Isometry3d::Identity());
  const auto& k = frame.intrinsics;
  auto depth_at = [&](double x, double z) {
    const int u = static_cast<int>(std::lround(k.fx * x / z + k.cx));
    const int v = static_cast<int>(std::lround(k.cy));
    return frame.depth_m[static_cast<std::size_t>(v) * frame.width + u];
  };
  // The cap is a flat disc at z = 1.0; the sphere's pole at z = 0.9 is flattened by the
  // tessellation by at most r (1 - cos(pi / 24)) = 0.86 mm.
  EXPECT_NEAR(depth_at(-0.2, 1.0), 1.0, 1e-5);
  EXPECT_NEAR(depth_at(0.2, 0.9), 0.9, 0.9e-3);
}

long ResidentKiB() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      long kib = 0;
      status >> kib;
      return kib;
    }
  }
  return -1;
}

// Thousands of frames in one process without memory growth: after a warm-up (llvmpipe
// compiles its shaders and the buffers reach their size), the resident set stays put.
// 2 MiB of slack is far below one leaked 160x120 frame per 100 renders (3000 frames).
TEST(Camera, ThousandsOfFramesDoNotGrowMemory) {
  Camera camera(SmallParams(160, 120));
  RenderScene scene;
  scene.primitives.push_back(Box(Eigen::Isometry3d(Eigen::Translation3d(0, 0, 1.0)),
                                 {0.3, 0.3, 0.3}, {0.5f, 0.5f, 0.9f}));
  CameraFrame frame;
  for (int i = 0; i < 200; ++i) camera.Render(scene, Eigen::Isometry3d::Identity(), &frame);
  const long before = ResidentKiB();
  for (int i = 0; i < 3000; ++i) {
    Eigen::Isometry3d X_WC(Eigen::AngleAxisd(0.001 * i, Eigen::Vector3d::UnitY()));
    camera.Render(scene, X_WC, &frame);
  }
  const long after = ResidentKiB();
  ASSERT_GT(before, 0);
  EXPECT_LT(after - before, 2048) << "RSS grew from " << before << " to " << after << " KiB";
}

}  // namespace
}  // namespace faultline::sim

namespace faultline::sim {
namespace {

// A scene with every primitive kind, tilted, at several depths, partly crossing the near
// plane and partly outside the view; labelled as objects 0.. so each primitive's pixels are
// known.
RenderScene EveryShape() {
  RenderScene scene;
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  RenderPrimitive ground;
  ground.shape = PrimitiveShape::kPlane;
  ground.X_WG = Eigen::Translation3d(0.0, 0.4, 0.0) * Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX());
  ground.size_m = Eigen::Vector3d(3.0, 5.0, 0.0);
  scene.primitives.push_back(ground);
  scene.primitives.push_back(Box(Eigen::Translation3d(-0.3, 0.1, 1.4) * tilt, {0.2, 0.15, 0.25}, {0.9f, 0.2f, 0.1f}));
  RenderPrimitive cylinder = Box(Eigen::Translation3d(0.05, 0.0, 1.1) * tilt, {0.08, 0.08, 0.3}, {0.2f, 0.9f, 0.1f});
  cylinder.shape = PrimitiveShape::kCylinder;
  scene.primitives.push_back(cylinder);
  RenderPrimitive sphere = Box(Eigen::Translation3d(0.35, -0.1, 1.6) * tilt, {0.12, 0.12, 0.12}, {0.2f, 0.2f, 0.9f});
  sphere.shape = PrimitiveShape::kSphere;
  scene.primitives.push_back(sphere);
  RenderPrimitive mesh = Box(Eigen::Translation3d(-0.1, -0.3, 0.9) * tilt, {0.3, 0.2, 0.25}, {0.9f, 0.9f, 0.1f});
  mesh.shape = PrimitiveShape::kMesh;  // a tetrahedron, scaled
  const Eigen::Vector3f v[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& [i, j, k] : {std::array{0, 1, 2}, std::array{0, 1, 3}, std::array{0, 2, 3}, std::array{1, 2, 3}}) {
    mesh.mesh_vertices.insert(mesh.mesh_vertices.end(), {v[i], v[j], v[k]});
  }
  scene.primitives.push_back(mesh);
  scene.primitives.push_back(Box(Eigen::Translation3d(-0.5, 0.35, 0.05) * tilt, {0.3, 0.3, 0.3}, {0.5f, 0.5f, 0.5f}));
  scene.primitives.push_back(Box(Eigen::Translation3d(0.9, 0.0, 1.0) * tilt, {0.4, 0.3, 0.3}, {0.5f, 0.5f, 0.5f}));
  for (std::size_t p = 1; p < scene.primitives.size(); ++p) scene.primitives[p].object = static_cast<int>(p);
  return scene;
}

// Window depth's resolution at camera Z z: one step of the 24-bit buffer, dz/dd * 2^-24
// with dz/dd = z^2 (f - n) / (n f).
double DepthStep(const CameraParams& p, double z) {
  return z * z * (p.far_m - p.near_m) / (p.near_m * p.far_m) * 0x1.0p-24;
}

// SceneRays against the rendered depth of the same scene, pixel by pixel. Where both see a
// surface they agree within four depth steps (llvmpipe interpolates window depth in single
// precision, whose spacing near d = 1 is one 24-bit step, before the buffer rounds it to 24
// bits), plus the tessellation: a sphere's facets lie
// up to r (1 - cos(pi / 24)) = 0.86% of r inside it (the rings are 7.5 degrees apart); where
// only one does, the pixel centre is within the rasteriser's rounding of a silhouette, so
// such pixels are a small share of the silhouettes.
TEST(SceneRays, DepthEqualsTheRenderedDepthAtPixelCentres) {
  const CameraParams params = SmallParams(320, 240);
  Camera camera(params);
  const RenderScene scene = EveryShape();
  const Eigen::Isometry3d X_WC = Eigen::Translation3d(0.02, -0.01, 0.0) * Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY());
  const CameraFrame frame = camera.Render(scene, X_WC);
  SceneRays rays;
  rays.Set(scene, X_WC, camera.intrinsics(), params.near_m, params.far_m);
  const double sphere_sag = 0.12 * (1.0 - std::cos(std::numbers::pi / 24));
  int both = 0, only_one = 0, edges = 0;
  for (int v = 0; v < params.height; ++v) {
    for (int u = 0; u < params.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * params.width + u;
      const float rendered = frame.depth_m[i];
      const float cast = rays.DepthAt(u, v);
      // A silhouette pixel: a 4-neighbour shows another label.
      const bool edge = (u > 0 && frame.labels[i - 1] != frame.labels[i]) ||
                        (u + 1 < params.width && frame.labels[i + 1] != frame.labels[i]) ||
                        (v > 0 && frame.labels[i - params.width] != frame.labels[i]) ||
                        (v + 1 < params.height && frame.labels[i + params.width] != frame.labels[i]);
      edges += edge;
      if ((rendered > 0.f) != (cast > 0.f)) {
        ++only_one;
        EXPECT_TRUE(edge) << "pixel (" << u << ", " << v << ") rendered " << rendered << " cast " << cast;
        continue;
      }
      if (rendered == 0.f) continue;
      ++both;
      // The sag is radial; along the ray it is the sag over the cosine of the incidence
      // (at most: Z is the ray length over |d_C| >= 1).
      double sag = 0.0;
      if (frame.labels[i] == PixelLabel(scene.primitives[3])) {
        const Eigen::Vector3d d_C((u - camera.intrinsics().cx) / camera.intrinsics().fx,
                                  (v - camera.intrinsics().cy) / camera.intrinsics().fy, 1.0);
        const Eigen::Vector3d p_W = X_WC * (static_cast<double>(cast) * d_C);
        const Eigen::Vector3d n_W = (p_W - scene.primitives[3].X_WG.translation()).normalized();
        sag = sphere_sag / std::abs(n_W.dot((X_WC.linear() * d_C).normalized()));
      }
      const double tolerance = 4.0 * DepthStep(params, rendered) + sag;
      if (!edge) {
        EXPECT_NEAR(cast, rendered, tolerance) << "pixel (" << u << ", " << v << ")";
      }
    }
  }
  EXPECT_GT(both, params.width * params.height / 2);
  EXPECT_LE(only_one, edges / 50) << "of " << edges << " silhouette pixels";
  SceneRays none;
  EXPECT_EQ(none.DepthAt(10, 10), 0.f);
}

// The self filter drawn in the colour pass drops what the former way dropped: the hull
// rendered alone, then per pixel hull_z <= scene_z + margin (or the scene has no return).
// The two differ only where hull_z - margin and scene_z are within the depth buffer's
// resolution (the shader's single precision and the buffer's 24 bits, a few steps), and
// colour and labels are the scene's whatever the hull.
TEST(Camera, SelfFilterDropsWhatTwoSeparateRendersWouldDrop) {
  const CameraParams params = SmallParams(320, 240);
  Camera camera(params);
  const RenderScene scene = EveryShape();
  RenderScene hull;  // a padded "arm" over the box and the cylinder, one link beyond the ground's edge
  RenderPrimitive link = Box(Eigen::Translation3d(-0.15, 0.05, 1.15) * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()),
                             {0.5, 0.06, 0.06}, {0.2f, 0.2f, 0.2f});
  link.robot_link = true;
  hull.primitives.push_back(link);
  RenderPrimitive finger = link;
  finger.shape = PrimitiveShape::kCylinder;
  finger.X_WG = Eigen::Translation3d(0.05, 0.02, 1.05) * Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitX());
  finger.size_m = Eigen::Vector3d(0.03, 0.03, 0.2);
  hull.primitives.push_back(finger);
  RenderPrimitive sky = link;
  sky.X_WG = Eigen::Translation3d(0.0, -0.7, 1.5);
  sky.size_m = Eigen::Vector3d(0.4, 0.1, 0.1);
  hull.primitives.push_back(sky);
  const Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  const CameraFrame plain = camera.Render(scene, X_WC);
  const CameraFrame alone = camera.Render(hull, X_WC);
  for (const double margin : {0.0, 0.02, 0.2}) {
    const SelfFilter filter{&hull, margin};
    CameraFrame filtered;
    camera.Render(scene, X_WC, &filtered, &filter);
    EXPECT_EQ(filtered.rgb8, plain.rgb8);
    EXPECT_EQ(filtered.labels, plain.labels);
    int dropped = 0, differ = 0;
    for (std::size_t i = 0; i < plain.depth_m.size(); ++i) {
      const float z = plain.depth_m[i], robot = alone.depth_m[i];
      const bool drop = robot > 0.f && (z == 0.f || robot <= z + static_cast<float>(margin));
      dropped += drop;
      const float got = filtered.depth_m[i];
      EXPECT_TRUE(got == 0.f || got == z) << "margin " << margin << " pixel " << i;
      if (got != (drop ? 0.f : z)) {
        ++differ;
        EXPECT_NEAR(robot - margin, z, 8.0 * DepthStep(params, z)) << "margin " << margin << " pixel " << i;
      }
    }
    EXPECT_GT(dropped, 500) << "margin " << margin;
    EXPECT_LE(differ, 2) << "margin " << margin;
  }
  const SelfFilter bad{&hull, -0.01};
  CameraFrame frame;
  EXPECT_THROW(camera.Render(scene, X_WC, &frame, &bad), std::invalid_argument);
}

// The label buffer comes out of the colour pass (the label rides in the alpha channel, which
// the lighting must leave alone). Checked against a second way to find whose surface a pixel
// shows: each primitive rendered alone. A pixel shows the primitive whose lone
// depth equals the scene's depth there; its label must be that primitive's, and no return must read kLabelNothing. The
// scene has every label kind, faces lit from every side, and occlusion between them.
TEST(Camera, LabelsNameThePrimitiveEachPixelShows) {
  Camera camera(SmallParams(160, 120));
  RenderScene scene;
  RenderPrimitive ground;
  ground.shape = PrimitiveShape::kPlane;
  ground.X_WG = Eigen::Translation3d(0.0, 0.4, 0.0) * Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitX());
  ground.size_m = Eigen::Vector3d(3.0, 5.0, 0.0);
  ground.rgb = Eigen::Vector3f(0.5f, 0.5f, 0.5f);
  scene.primitives.push_back(ground);  // static: object -1, not a link
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  for (int k = 0; k < 3; ++k) {
    RenderPrimitive o = Box(Eigen::Translation3d(-0.3 + 0.3 * k, 0.1, 1.4) * tilt, Eigen::Vector3d(0.2, 0.15, 0.25),
                            Eigen::Vector3f(0.9f, 0.2f + 0.3f * static_cast<float>(k), 0.1f));
    o.shape = k == 1 ? PrimitiveShape::kCylinder : k == 2 ? PrimitiveShape::kSphere : PrimitiveShape::kBox;
    if (k > 0) o.size_m = Eigen::Vector3d(0.1, 0.1, 0.3);
    o.object = 10 * k;
    scene.primitives.push_back(o);
  }
  RenderPrimitive link = Box(Eigen::Translation3d(-0.1, 0.0, 0.9) * tilt, Eigen::Vector3d(0.08, 0.3, 0.08),
                             Eigen::Vector3f(0.2f, 0.2f, 0.2f));
  link.robot_link = true;  // in front of the objects: occludes part of them
  scene.primitives.push_back(link);
  const Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  const CameraFrame full = camera.Render(scene, X_WC);
  ASSERT_EQ(full.labels.size(), full.depth_m.size());
  std::vector<std::vector<float>> alone(scene.primitives.size());
  for (std::size_t p = 0; p < scene.primitives.size(); ++p) {
    RenderScene one;
    one.primitives.push_back(scene.primitives[p]);
    alone[p] = camera.Render(one, X_WC).depth_m;
  }
  int wrong = 0, unexplained = 0;
  std::vector<int> seen(scene.primitives.size(), 0);
  for (std::size_t i = 0; i < full.depth_m.size(); ++i) {
    if (full.depth_m[i] == 0.f) {
      wrong += full.labels[i] != kLabelNothing;
      continue;
    }
    std::optional<std::size_t> shown;
    for (std::size_t p = 0; p < scene.primitives.size(); ++p) {
      if (alone[p][i] == full.depth_m[i]) shown = p;
    }
    if (!shown) {
      ++unexplained;
      continue;
    }
    ++seen[*shown];
    wrong += full.labels[i] != PixelLabel(scene.primitives[*shown]);
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(unexplained, 0);
  for (std::size_t p = 0; p < seen.size(); ++p) EXPECT_GT(seen[p], 20) << scene.primitives[p].name << " " << p;
  EXPECT_EQ(PixelLabel(scene.primitives[0]), kLabelStatic);
  EXPECT_EQ(PixelLabel(scene.primitives[3]), kLabelFirstObject + 20);
  EXPECT_EQ(PixelLabel(scene.primitives[4]), kLabelRobot);
  RenderPrimitive too_many = scene.primitives[1];
  too_many.object = kMaxLabelledObjects;
  EXPECT_THROW(PixelLabel(too_many), std::invalid_argument);
}

}  // namespace
}  // namespace faultline::sim
