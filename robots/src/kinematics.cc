#include "faultline/robots/kinematics.h"

#include <cmath>
#include <numbers>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>

namespace faultline::robots {

struct ChainKinematics::Impl {
  KDL::Chain chain;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk;
  // LMA keeps scratch matrices; building it per call costs more than a warm solve.
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> ik;
  int ik_iterations = 0;
};

namespace {

Eigen::Isometry3d ToEigen(const KDL::Frame& f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()(r) = f.p(r);
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = f.M(r, c);
  }
  return X;
}

KDL::Frame ToKdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

KDL::JntArray ToKdl(const Eigen::VectorXd& q) {
  KDL::JntArray out(static_cast<unsigned>(q.size()));
  out.data = q;
  return out;
}

}  // namespace

ChainKinematics::ChainKinematics(const RobotModel& model, const std::string& root, const std::string& tip)
    : impl_(std::make_unique<Impl>()) {
  KDL::Tree tree;
  if (!kdl_parser::treeFromString(model.urdf_xml, tree)) {
    throw UrdfError(model.source + ": kdl_parser cannot build a KDL tree");
  }
  if (!tree.getChain(root, tip, impl_->chain)) {
    throw UrdfError(model.source + ": no kinematic chain from link '" + root + "' to link '" + tip + "'");
  }
  for (const KDL::Segment& s : impl_->chain.segments) {
    if (s.getJoint().getType() == KDL::Joint::None) continue;
    const std::string& name = s.getJoint().getName();
    const Joint& j = model.joints.at(static_cast<std::size_t>(model.JointIndex(name)));
    joint_names_.push_back(name);
    lower_.conservativeResize(lower_.size() + 1);
    upper_.conservativeResize(upper_.size() + 1);
    lower_(lower_.size() - 1) = j.lower;
    upper_(upper_.size() - 1) = j.upper;
  }
  impl_->fk = std::make_unique<KDL::ChainFkSolverPos_recursive>(impl_->chain);
}

ChainKinematics::~ChainKinematics() = default;

Eigen::Isometry3d ChainKinematics::Forward(const Eigen::VectorXd& q) const {
  KDL::Frame f;
  impl_->fk->JntToCart(ToKdl(q), f);
  return ToEigen(f);
}

std::optional<Eigen::VectorXd> ChainKinematics::Inverse(const Eigen::Isometry3d& X_RT, const Eigen::VectorXd& q_seed,
                                                        const IkParams& params) const {
  // LMA minimises the weighted 6D pose error, which also works for chains with fewer
  // than 6 joints whenever the target is consistent with them (e.g. a top-down grasp
  // for a 5-joint arm). Its tolerance applies to the squared weighted error.
  if (!impl_->ik || impl_->ik_iterations != params.max_iterations) {
    const Eigen::Matrix<double, 6, 1> weights = Eigen::Matrix<double, 6, 1>::Ones();
    impl_->ik = std::make_unique<KDL::ChainIkSolverPos_LMA>(impl_->chain, weights, 1e-10, params.max_iterations, 1e-12);
    impl_->ik_iterations = params.max_iterations;
  }
  KDL::JntArray q_out(impl_->chain.getNrOfJoints());
  impl_->ik->CartToJnt(ToKdl(q_seed), ToKdl(X_RT), q_out);
  Eigen::VectorXd q = q_out.data;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    // LMA ignores limits; bring revolute angles back to the seed's turn first.
    if (std::isfinite(lower_(i))) {
      constexpr double kTwoPi = 2.0 * std::numbers::pi;
      while (q(i) > upper_(i) && q(i) - kTwoPi >= lower_(i)) q(i) -= kTwoPi;
      while (q(i) < lower_(i) && q(i) + kTwoPi <= upper_(i)) q(i) += kTwoPi;
      if (q(i) < lower_(i) || q(i) > upper_(i)) return std::nullopt;
    }
  }
  const Eigen::Isometry3d X = Forward(q);
  const double position_error = (X.translation() - X_RT.translation()).norm();
  const double angle_error = Eigen::AngleAxisd(X.linear().transpose() * X_RT.linear()).angle();
  if (position_error > params.position_tolerance_m || angle_error > params.orientation_tolerance_rad) {
    return std::nullopt;
  }
  return q;
}

}  // namespace faultline::robots
