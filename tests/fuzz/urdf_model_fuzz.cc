// Fuzz target: the URDF loader (robots::LoadRobotModelFromString: the loader's own XML
// checks over tinyxml2, then urdfdom, assimp for meshes and the loader's validation),
// and the kinematics (KDL, through kdl_parser on the same text) of an accepted model.
//
// Boundary: the model and its chains; building the Bullet multibody from it (sim::World)
// needs the simulator and is not fuzzed. Only faultline's code is coverage-instrumented:
// urdfdom, tinyxml2, KDL and assimp are Debian's builds. Relative mesh paths resolve
// against robots/urdf/, as for the bundled robot.
#include <cmath>
#include <cstdlib>
#include <string>

#include <Eigen/Core>

#include "faultline/robots/kinematics.h"
#include "faultline/robots/robot_model.h"
#include "fuzz_targets.h"

namespace faultline::fuzz {

int UrdfModelInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  robots::RobotModel model;
  try {
    model = robots::LoadRobotModelFromString(text, "fuzz.urdf", FAULTLINE_SOURCE_DIR "/robots/urdf");
  } catch (const robots::UrdfError&) {
    return 0;  // the documented refusal
  }
  // An accepted model is the tree robot_model.h promises: a root, every other link after
  // its parent, joints[i] leading to links[i + 1], names that look up to themselves ...
  if (model.links.empty() || model.joints.size() + 1 != model.links.size()) std::abort();
  if (model.links[0].parent_joint != -1) std::abort();
  for (std::size_t i = 0; i < model.joints.size(); ++i) {
    const robots::Joint& j = model.joints[i];
    if (j.child_link != static_cast<int>(i) + 1 || j.parent_link < 0 || j.parent_link >= j.child_link) std::abort();
    if (model.links[i + 1].parent_joint != static_cast<int>(i)) std::abort();
    if (model.JointIndex(j.name) != static_cast<int>(i)) std::abort();
    if (j.type != robots::JointType::kFixed && std::abs(j.axis.norm() - 1.0) > 1e-9) std::abort();
  }
  for (std::size_t i = 0; i < model.links.size(); ++i) {
    if (model.LinkIndex(model.links[i].name) != static_cast<int>(i)) std::abort();
  }
  // ... and KDL reads the same text into a chain from the root to the last link (every
  // link is reachable from the root), or refuses with UrdfError as documented.
  try {
    const robots::ChainKinematics chain(model, model.links.front().name, model.links.back().name);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(chain.num_joints());
    for (int k = 0; k < chain.num_joints(); ++k) {
      const double lo = chain.lower()[k], hi = chain.upper()[k];
      q[k] = std::isfinite(lo) && std::isfinite(hi) ? 0.5 * (lo + hi) : 0.0;
    }
    (void)chain.Forward(q);
  } catch (const robots::UrdfError&) {
  }
  return 0;
}

}  // namespace faultline::fuzz

#ifndef FAULTLINE_FUZZ_NO_MAIN
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return faultline::fuzz::UrdfModelInput(data, size);
}
#endif
