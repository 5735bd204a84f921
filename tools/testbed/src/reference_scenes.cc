#include "faultline/testbed/reference_scenes.h"

#include <cmath>
#include <numbers>

#include "faultline/sim/world.h"
#include "faultline/sim/world_config.h"

namespace faultline::testbed {

const std::vector<BundledObject>& BundledObjects() {
  static const std::vector<BundledObject> objects = {
      {"red_box", sim::PrimitiveShape::kBox, {0.05, 0.05, 0.05}, {0.9f, 0.1f, 0.1f}},
      {"green_box", sim::PrimitiveShape::kBox, {0.05, 0.05, 0.05}, {0.1f, 0.8f, 0.1f}},
      {"blue_box", sim::PrimitiveShape::kBox, {0.05, 0.05, 0.05}, {0.1f, 0.2f, 0.9f}},
      {"yellow_cylinder", sim::PrimitiveShape::kCylinder, {0.03, 0.03, 0.10}, {0.9f, 0.85f, 0.1f}},
  };
  return objects;
}

double ObjectHeight(const BundledObject& object) { return object.size_m.z(); }

Eigen::Vector3d Placement::Centre() const {
  return {x_m, y_m, support_z_m + 0.5 * ObjectHeight(BundledObjects()[object])};
}

sim::CameraParams CameraParamsVga() {
  sim::CameraParams params;
  params.width = 640;
  params.height = 480;
  params.fov_deg = 58.0;
  return params;
}

Eigen::Isometry3d X_RC() {
  // Optical axis along the base's +x, image right along -y, image down along -z; then
  // pitch down by 45 deg about the camera's x axis.
  Eigen::Matrix3d R_RC0;
  R_RC0.col(0) = -Eigen::Vector3d::UnitY();
  R_RC0.col(1) = -Eigen::Vector3d::UnitZ();
  R_RC0.col(2) = Eigen::Vector3d::UnitX();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_RC0 * Eigen::AngleAxisd(-std::numbers::pi / 4, Eigen::Vector3d::UnitX()).matrix();
  X.translation() = Eigen::Vector3d(0.1, 0.0, 1.0);
  return X;
}

sim::RenderScene MakeScene(const std::vector<Placement>& placements, bool with_table) {
  sim::RenderScene scene;
  sim::RenderPrimitive ground;
  ground.shape = sim::PrimitiveShape::kPlane;
  ground.size_m = {5.0, 5.0, 0.0};
  ground.rgb = {0.5f, 0.5f, 0.5f};
  ground.name = "ground";
  scene.primitives.push_back(ground);
  if (with_table) {
    sim::RenderPrimitive table;
    table.shape = sim::PrimitiveShape::kBox;
    table.size_m = {0.5, 0.8, kTableTopZ};
    table.X_WG.translation() = Eigen::Vector3d(kTableX, kTableY, 0.5 * kTableTopZ);
    table.rgb = {0.55f, 0.35f, 0.2f};
    table.name = "table";
    scene.primitives.push_back(table);
  }
  for (const Placement& p : placements) {
    const BundledObject& o = BundledObjects()[p.object];
    sim::RenderPrimitive prim;
    prim.shape = o.shape;
    prim.size_m = o.size_m;
    prim.rgb = o.rgb;
    prim.X_WG = sim::ToIsometry({p.x_m, p.y_m, p.yaw_rad}, p.Centre().z());
    prim.object = p.object;
    prim.name = o.name;
    scene.primitives.push_back(prim);
  }
  return scene;
}

std::vector<Placement> RandomLayout(std::mt19937_64* rng) {
  // Uniform doubles by hand: std::uniform_real_distribution differs across libraries and
  // layouts must be the same everywhere.
  auto uniform = [rng](double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>((*rng)() >> 11) * 0x1.0p-53;
  };
  std::vector<Placement> layout;
  for (int i = 0; i < static_cast<int>(BundledObjects().size()); ++i) {
    if (uniform(0.0, 1.0) >= 0.75) continue;
    // Rejection sampling: 12 cm between centres keeps objects from touching (largest
    // footprint radius 3.6 cm) while allowing clutter.
    for (int attempt = 0; attempt < 1000; ++attempt) {
      Placement p{i, uniform(0.65, 1.45), uniform(-0.3, 0.3), uniform(0.0, std::numbers::pi), 0.0};
      bool free = true;
      for (const Placement& q : layout) {
        free = free && std::hypot(p.x_m - q.x_m, p.y_m - q.y_m) >= 0.12;
      }
      if (free) {
        layout.push_back(p);
        break;
      }
    }
  }
  return layout;
}

std::vector<perception::ObjectModel> BundledObjectModels(sim::Camera* camera) {
  std::vector<perception::ObjectModel> models;
  for (int i = 0; i < static_cast<int>(BundledObjects().size()); ++i) {
    const BundledObject& o = BundledObjects()[i];
    sim::RenderScene alone = MakeScene({Placement{i, 0.9, 0.0, 0.0, 0.0}});
    alone.primitives.erase(alone.primitives.begin());  // no ground: background reads 0
    const sim::CameraFrame frame = camera->Render(alone, X_RC());
    perception::ObjectModel m;
    m.name = o.name;
    m.shape = o.shape == sim::PrimitiveShape::kBox ? perception::ObjectShape::kBox
                                                    : perception::ObjectShape::kCylinder;
    // The renderer's cylinder is (radius, radius, height); perception's, as sim::ObjectSpec's,
    // (diameter, diameter, height).
    m.size_m = o.shape == sim::PrimitiveShape::kCylinder
                   ? Eigen::Vector3d(2.0 * o.size_m.x(), 2.0 * o.size_m.y(), o.size_m.z())
                   : o.size_m;
    m.appearance = perception::TemplateFromFrame(
        ToPerceptionFrame(frame, Eigen::Isometry3d::Identity()));
    models.push_back(m);
  }
  return models;
}

perception::MarkerModel MapMarkerModel(const sim::MarkerSpec& spec, sim::Camera* camera,
                                       const Eigen::Isometry3d& X_RC) {
  sim::MarkerSpec at_template = spec;
  at_template.center_xy_m = Eigen::Vector2d(0.9, 0.0);
  sim::RenderScene alone;
  alone.primitives.push_back(sim::MarkerPrimitive(at_template));
  perception::MarkerModel m;
  m.name = spec.name;
  m.center_xy_m = spec.center_xy_m;
  m.diameter_m = spec.diameter_m;
  m.appearance = perception::TemplateFromFrame(ToPerceptionFrame(camera->Render(alone, X_RC), Eigen::Isometry3d::Identity()));
  return m;
}

}  // namespace faultline::testbed
