#include "faultline/sim/world.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/CollisionShapes/btStaticPlaneShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyGearConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include "faultline/sim/random.h"

namespace faultline::sim {
namespace {

// Collision groups: the robot never collides with itself (the arm folds over the
// base); everything else collides with everything.
constexpr int kStaticGroup = btBroadphaseProxy::StaticFilter;
constexpr int kObjectGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kRobotGroup = 1 << 6;
constexpr int kAll = btBroadphaseProxy::AllFilter;

// Convex-plane and convex-convex pairs otherwise add one contact point per step and rely
// on the manifold cache, which lets a resting box rock and creep; the multipoint variants
// find a whole face's contacts at once, with PyBullet's settings: 3 perturbation
// iterations, used when a pair has fewer than 3 contact points.
constexpr int kMultipointIterations = 3;
constexpr int kMultipointMinPoints = 3;

// A motor's velocity gain (Bullet's kd): 1 aims each step at the commanded velocity.
constexpr double kVelocityGain = 1.0;

// An object whose centre is below this height has fallen through the ground.
constexpr double kFellThroughZ_m = -0.5;

// A pad touches an object when one of their contact points is closer than this.
constexpr double kPadTouchDistance_m = 1e-3;

// The ground as drawn: the floor, a grey square.
constexpr double kGroundHalfSize_m = kFloorHalfSize_m;
constexpr float kGroundGrey = 0.6f;

// Radius of the point-sized collider that keeps a link without collision geometry in
// its motor's simulation island (World::Impl::AddLinkColliders); it collides with nothing.
constexpr double kIslandAnchorRadius_m = 1e-3;

btVector3 ToBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d ToEigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

btTransform ToBt(const Eigen::Isometry3d& X) {
  const Eigen::Quaterniond q(X.linear());
  return btTransform(btQuaternion(q.x(), q.y(), q.z(), q.w()), ToBt(X.translation()));
}

Eigen::Isometry3d ToEigen(const btTransform& t) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  const btQuaternion q = t.getRotation();
  X.linear() = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
  X.translation() = ToEigen(t.getOrigin());
  return X;
}

btQuaternion ToBtQuat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// The table's box frame: centred over its footprint, halfway between floor and top.
Eigen::Isometry3d TablePose(const TableSpec& t) {
  return ToIsometry(Pose2{t.center_xy_m.x(), t.center_xy_m.y(), t.yaw_rad}, t.size_m.z() / 2.0);
}

}  // namespace

struct World::Impl {
  WorldConfig config;
  const robots::RobotModel& robot;
  std::unique_ptr<robots::ChainKinematics> arm;
  // Time is steps x dt rather than a running sum, so it carries no rounding drift.
  std::int64_t steps = 0;
  double time_s = 0.0;
  PhysicsHealth health;
  RandomStream pressure_noise;
  // Fault hooks: the gripper command as the controller gave it (its force bound
  // before scaling), and the odometry error.
  double gripper_force_N = 0.0;
  bool gripper_closing = false;
  std::optional<double> gripper_hold_m;
  double grip_force_scale = 1.0;
  Pose2 odometry_error;
  Eigen::Vector3d odometry_error_rate_W = Eigen::Vector3d::Zero();

  // Bullet, in construction order (destroyed in reverse by ~Impl).
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld dynamics{&dispatcher, &broadphase, &solver, &collision_config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::unique_ptr<btMultiBody> multibody;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<std::unique_ptr<btRigidBody>> objects;

  // Robot wiring: Bullet link index = model link index - 1 (model link 0 is the base).
  std::vector<btMultiBodyLinkCollider*> link_collider;  // by model link, may be null
  std::vector<btMultiBodyJointMotor*> motor;            // by model joint, null for fixed
  std::array<int, 3> base_joints{};                     // x, y, yaw (model joint indices)
  std::vector<int> arm_joints;
  std::array<int, 2> finger_joints{};
  std::array<int, 2> pad_links{};
  int grasp_link = 0;
  int camera_link = 0;

  Impl(const WorldConfig& c, const robots::RobotModel& r)
      : config(c), robot(r), pressure_noise(c.seed, StreamId::kPressureNoise) {}

  ~Impl() {
    for (auto& o : objects) dynamics.removeRigidBody(o.get());
    for (auto& m : constraints) dynamics.removeMultiBodyConstraint(m.get());
    for (auto& col : colliders) dynamics.removeCollisionObject(col.get());
    if (multibody) dynamics.removeMultiBody(multibody.get());
    for (auto& s : statics) dynamics.removeCollisionObject(s.get());
  }

  btCollisionShape* Own(std::unique_ptr<btCollisionShape> shape) {
    shapes.push_back(std::move(shape));
    return shapes.back().get();
  }

  int Joint(const std::string& name) const {
    try {
      return robot.JointIndex(name);
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument(robot.source + ": " + e.what() + " (named in the robot configuration)");
    }
  }
  int Link(const std::string& name) const {
    try {
      return robot.LinkIndex(name);
    } catch (const std::out_of_range& e) {
      throw std::invalid_argument(robot.source + ": " + e.what() + " (named in the robot configuration)");
    }
  }

  btCollisionShape* GeometryShape(const robots::Geometry& g) {
    switch (g.shape) {
      case robots::GeometryShape::kBox: return Own(std::make_unique<btBoxShape>(ToBt(g.size_m / 2.0)));
      case robots::GeometryShape::kCylinder:
        return Own(std::make_unique<btCylinderShapeZ>(btVector3(g.size_m.x(), g.size_m.x(), g.size_m.z() / 2.0)));
      case robots::GeometryShape::kSphere: return Own(std::make_unique<btSphereShape>(g.size_m.x()));
      case robots::GeometryShape::kMesh: {
        // Meshes collide as their convex hull, which keeps contacts cheap and stable.
        auto hull = std::make_unique<btConvexHullShape>();
        for (const Eigen::Vector3f& v : g.mesh_vertices) {
          hull->addPoint(ToBt(v.cast<double>().cwiseProduct(g.size_m)), false);
        }
        hull->recalcLocalAabb();
        hull->optimizeConvexHull();
        return Own(std::move(hull));
      }
    }
    throw std::logic_error("unhandled geometry shape");
  }

  void AddStatic(btCollisionShape* shape, const btTransform& X, double friction) {
    auto body = std::make_unique<btCollisionObject>();
    body->setCollisionShape(shape);
    body->setWorldTransform(X);
    body->setFriction(friction);
    dynamics.addCollisionObject(body.get(), kStaticGroup, kAll ^ kStaticGroup);
    statics.push_back(std::move(body));
  }

  // The robot, in a fixed order (Bullet's results depend on the order of bodies and
  // constraints): the multibody, its initial base pose, link colliders, joint motors and
  // limits, mimic gears, then the arm, gripper and camera wiring.
  void BuildRobot() {
    CreateMultiBody();
    SetInitialBasePose();
    AddLinkColliders();
    AddJointMotorsAndLimits();
    AddMimicGears();
    WireArm();
    WireGripperAndCamera();
    UpdateTransforms();
  }

  // One Featherstone link per model link after the root; the root is fixed: the base
  // moves through its planar joints.
  void CreateMultiBody() {
    const auto& links = robot.links;
    const int num_links = static_cast<int>(links.size()) - 1;
    const robots::Link& root = links[0];
    multibody = std::make_unique<btMultiBody>(num_links, root.mass_kg, ToBt(root.inertia_diag_kgm2),
                                              /*fixedBase=*/true, /*canSleep=*/false);
    multibody->setBaseWorldTransform(ToBt(root.X_LI));
    for (int i = 1; i <= num_links; ++i) SetupLink(i);
    multibody->finalizeMultiDof();
    // Real joints have no built-in viscous damping in this model; Bullet's default adds some.
    multibody->setLinearDamping(0.0);
    multibody->setAngularDamping(0.0);
    multibody->setHasSelfCollision(false);
    dynamics.addMultiBody(multibody.get(), kRobotGroup, kAll ^ kRobotGroup);
  }

  // Model link i (>= 1) as Bullet link i - 1, jointed to its parent by its parent joint.
  void SetupLink(int i) {
    const robots::Link& link = robot.links[static_cast<std::size_t>(i)];
    const robots::Joint& j = robot.joints[static_cast<std::size_t>(link.parent_joint)];
    const robots::Link& parent = robot.links[static_cast<std::size_t>(j.parent_link)];
    // Bullet's link frames are the principal inertial frames: Ip (parent), Ic (child).
    const Eigen::Isometry3d X_IpJ = parent.X_LI.inverse() * j.X_PJ;
    const Eigen::Matrix3d R_IcJ = link.X_LI.linear().transpose();
    const btQuaternion rot_parent_to_this = ToBtQuat(R_IcJ * X_IpJ.linear().transpose());
    const btVector3 parent_com_to_pivot = ToBt(X_IpJ.translation());
    const btVector3 pivot_to_com = ToBt(R_IcJ * link.X_LI.translation());
    const btVector3 axis = ToBt(R_IcJ * j.axis);
    const btScalar mass = link.mass_kg;
    const btVector3 inertia = ToBt(link.inertia_diag_kgm2);
    const int parent_index = j.parent_link - 1;
    switch (j.type) {
      case robots::JointType::kFixed:
        multibody->setupFixed(i - 1, mass, inertia, parent_index, rot_parent_to_this, parent_com_to_pivot,
                              pivot_to_com, true);
        break;
      case robots::JointType::kRevolute:
      case robots::JointType::kContinuous:
        multibody->setupRevolute(i - 1, mass, inertia, parent_index, rot_parent_to_this, axis,
                                 parent_com_to_pivot, pivot_to_com, true);
        break;
      case robots::JointType::kPrismatic:
        multibody->setupPrismatic(i - 1, mass, inertia, parent_index, rot_parent_to_this, axis,
                                  parent_com_to_pivot, pivot_to_com, true);
        break;
    }
  }

  void SetInitialBasePose() {
    base_joints = {Joint(config.robot.base_x_joint), Joint(config.robot.base_y_joint),
                   Joint(config.robot.base_yaw_joint)};
    const Pose2& p = config.robot.initial_pose;
    multibody->setJointPos(robot.joints[base_joints[0]].child_link - 1, p.x_m);
    multibody->setJointPos(robot.joints[base_joints[1]].child_link - 1, p.y_m);
    multibody->setJointPos(robot.joints[base_joints[2]].child_link - 1, p.yaw_rad);
  }

  void AddLinkColliders() {
    const auto& links = robot.links;
    const auto& joints = robot.joints;
    const int num_links = static_cast<int>(links.size()) - 1;
    link_collider.assign(links.size(), nullptr);
    // Bullet solves a joint motor in the simulation island of its link's collider and
    // drops it when the link has none, so a moving link without collision geometry
    // (the base's planar carriages) gets a point-sized collider that collides with
    // nothing.
    btCollisionShape* island_anchor = Own(std::make_unique<btSphereShape>(kIslandAnchorRadius_m));
    for (int i = 1; i <= num_links; ++i) {
      const robots::Link& link = links[i];
      const bool moving = joints[static_cast<std::size_t>(link.parent_joint)].type != robots::JointType::kFixed;
      if (link.collisions.empty()) {
        if (!moving) continue;
        auto anchor = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), i - 1);
        anchor->setCollisionShape(island_anchor);
        dynamics.addCollisionObject(anchor.get(), kRobotGroup, 0);
        multibody->getLink(i - 1).m_collider = anchor.get();
        colliders.push_back(std::move(anchor));
        continue;
      }
      auto compound = std::make_unique<btCompoundShape>();
      for (const robots::Geometry& g : link.collisions) {
        compound->addChildShape(ToBt(link.X_LI.inverse() * g.X_LG), GeometryShape(g));
      }
      auto collider = std::make_unique<btMultiBodyLinkCollider>(multibody.get(), i - 1);
      collider->setCollisionShape(Own(std::move(compound)));
      collider->setFriction(link.lateral_friction);
      dynamics.addCollisionObject(collider.get(), kRobotGroup, kAll ^ kRobotGroup);
      multibody->getLink(i - 1).m_collider = collider.get();
      link_collider[static_cast<std::size_t>(i)] = collider.get();
      colliders.push_back(std::move(collider));
    }
  }

  // One motor per moving joint, its impulse bounded by the URDF effort, plus limits.
  void AddJointMotorsAndLimits() {
    const auto& joints = robot.joints;
    motor.assign(joints.size(), nullptr);
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const robots::Joint& j = joints[k];
      if (j.type == robots::JointType::kFixed) continue;
      const int bullet_link = j.child_link - 1;
      auto m = std::make_unique<btMultiBodyJointMotor>(multibody.get(), bullet_link, 0.0,
                                                       j.effort * config.physics.dt_s);
      motor[k] = m.get();
      dynamics.addMultiBodyConstraint(m.get());
      constraints.push_back(std::move(m));
      if (std::isfinite(j.lower) && std::isfinite(j.upper)) {
        auto limit = std::make_unique<btMultiBodyJointLimitConstraint>(multibody.get(), bullet_link, j.lower,
                                                                       j.upper);
        dynamics.addMultiBodyConstraint(limit.get());
        constraints.push_back(std::move(limit));
      }
    }
  }

  // URDF <mimic>: q = multiplier * q_leader + offset, enforced by a gear constraint
  // (Bullet's rows: qd_A + ratio qd_B = 0 and q_A + ratio q_B = target).
  void AddMimicGears() {
    const auto& joints = robot.joints;
    for (const robots::Joint& j : joints) {
      if (j.mimic_joint.empty()) continue;
      const robots::Joint& leader = joints[static_cast<std::size_t>(Joint(j.mimic_joint))];
      auto gear = std::make_unique<btMultiBodyGearConstraint>(
          multibody.get(), j.child_link - 1, multibody.get(), leader.child_link - 1, btVector3(0, 0, 0),
          btVector3(0, 0, 0), btMatrix3x3::getIdentity(), btMatrix3x3::getIdentity());
      gear->setGearRatio(-j.mimic_multiplier);
      gear->setRelativePositionTarget(j.mimic_offset);
      gear->setErp(config.servo.mimic_erp);
      gear->setMaxAppliedImpulse(j.effort * config.physics.dt_s);
      dynamics.addMultiBodyConstraint(gear.get());
      constraints.push_back(std::move(gear));
    }
  }

  // The arm chain from the arm root to the grasp link, at its home joint positions.
  void WireArm() {
    arm = std::make_unique<robots::ChainKinematics>(robot, config.robot.arm_root_link, config.robot.grasp_link);
    for (const std::string& name : arm->joint_names()) arm_joints.push_back(Joint(name));
    if (config.robot.home_arm_q.size() != arm_joints.size()) {
      throw std::invalid_argument(robot.source + ": home_arm_q has " + std::to_string(config.robot.home_arm_q.size()) +
                                  " values for an arm of " + std::to_string(arm_joints.size()) + " joints");
    }
    for (std::size_t k = 0; k < arm_joints.size(); ++k) {
      multibody->setJointPos(BulletLink(arm_joints[k]), config.robot.home_arm_q[k]);
    }
  }

  // Fingers, pads, grasp frame and camera by name; the fingers start open.
  void WireGripperAndCamera() {
    finger_joints = {Joint(config.robot.left_finger_joint), Joint(config.robot.right_finger_joint)};
    pad_links = {Link(config.robot.left_pad_link), Link(config.robot.right_pad_link)};
    grasp_link = Link(config.robot.grasp_link);
    camera_link = Link(config.robot.camera_link);
    for (int pad : pad_links) {
      if (link_collider[static_cast<std::size_t>(pad)] == nullptr) {
        throw std::invalid_argument(robot.source + ": pad link '" + robot.links[pad].name +
                                    "' has no collision geometry");
      }
    }
    // Start with the fingers open, holding still at their targets.
    for (int f : finger_joints) multibody->setJointPos(robot.joints[f].child_link - 1, robot.joints[f].upper);
  }

  void UpdateTransforms() {
    btAlignedObjectArray<btQuaternion> scratch_q;
    btAlignedObjectArray<btVector3> scratch_m;
    multibody->forwardKinematics(scratch_q, scratch_m);
    multibody->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
  }

  void AddObject(const ObjectSpec& spec) {
    btCollisionShape* shape =
        spec.shape == ObjectShape::kBox
            ? Own(std::make_unique<btBoxShape>(ToBt(spec.size_m / 2.0)))
            : Own(std::make_unique<btCylinderShapeZ>(
                  btVector3(spec.size_m.x() / 2.0, spec.size_m.x() / 2.0, spec.size_m.z() / 2.0)));
    btVector3 inertia(0, 0, 0);
    shape->calculateLocalInertia(spec.mass_kg, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(spec.mass_kg, nullptr, shape, inertia);
    info.m_startWorldTransform = ToBt(ToIsometry(Pose2{spec.p_WO.x(), spec.p_WO.y(), spec.yaw_rad}, spec.p_WO.z()));
    info.m_friction = spec.friction;
    info.m_linearDamping = 0.0;
    info.m_angularDamping = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    // Sleeping bodies would change the contact set over time in ways that depend on
    // thresholds; keeping everything awake is simpler to reason about.
    body->setActivationState(DISABLE_DEACTIVATION);
    dynamics.addRigidBody(body.get(), kObjectGroup, kAll);
    objects.push_back(std::move(body));
  }

  void ApplyGripperForceBound() {
    for (int f : finger_joints) {
      motor[static_cast<std::size_t>(f)]->setMaxAppliedImpulse(gripper_force_N * grip_force_scale *
                                                               config.physics.dt_s);
    }
  }

  Pose2 TrueBasePose() const {
    return {JointPos(base_joints[0]), JointPos(base_joints[1]), JointPos(base_joints[2])};
  }

  btRigidBody& Object(int index) const { return *objects.at(static_cast<std::size_t>(index)); }

  int BulletLink(int joint) const { return robot.joints[static_cast<std::size_t>(joint)].child_link - 1; }
  double JointPos(int joint) const { return multibody->getJointPos(BulletLink(joint)); }
  double JointVel(int joint) const { return multibody->getJointVel(BulletLink(joint)); }

  void CheckHealth() {
    if (!health.valid) return;
    const double vmax = config.physics.max_speed_mps;
    // Every step runs it: the message is only formatted for a violation.
    std::optional<std::ostringstream> why;
    // Base (6) and joint velocities, in m/s or rad/s; a joint turning at
    // max_speed_mps rad/s is already absurd for a robot this size.
    const btScalar* velocities = multibody->getVelocityVector();
    for (int k = 0; k < 6 + multibody->getNumDofs(); ++k) {
      const double qd = velocities[k];
      if (!std::isfinite(qd) || std::abs(qd) > vmax) {
        why.emplace() << "robot joint velocity " << qd << " out of bounds";
        break;
      }
    }
    for (std::size_t i = 0; i < objects.size() && !why; ++i) {
      const btVector3 p = objects[i]->getWorldTransform().getOrigin();
      const btVector3 v = objects[i]->getLinearVelocity();
      const std::string& name = config.objects[i].name;
      if (!std::isfinite(p.x() + p.y() + p.z()) || !std::isfinite(v.length())) {
        why.emplace() << "non-finite state of object '" << name << "'";
      } else if (v.length() > vmax) {
        why.emplace() << "object '" << name << "' moves at " << v.length() << " m/s";
      } else if (p.z() < kFellThroughZ_m) {
        why.emplace() << "object '" << name << "' fell through the ground";
      }
    }
    if (why) {
      health.valid = false;
      *why << " at t = " << time_s << " s";
      health.reason = why->str();
    }
  }

  Eigen::Isometry3d LinkPose(int index) const {
    if (index == 0) return ToEigen(multibody->getBaseWorldTransform()) * robot.links[0].X_LI.inverse();
    const int b = index - 1;
    // Bullet keeps each link's principal inertial frame Ic; X_WL = X_WIc X_IcL.
    btMatrix3x3 R = multibody->localFrameToWorld(b, btMatrix3x3::getIdentity());
    Eigen::Isometry3d X_WI = Eigen::Isometry3d::Identity();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) X_WI.linear()(r, c) = R[r][c];
    }
    X_WI.translation() = ToEigen(multibody->localPosToWorld(b, btVector3(0, 0, 0)));
    return X_WI * robot.links[static_cast<std::size_t>(index)].X_LI.inverse();
  }

  template <typename F>
  void ForEachPadContact(Finger finger, F&& f) const {
    const btCollisionObject* pad = link_collider[static_cast<std::size_t>(pad_links[static_cast<int>(finger)])];
    const int n = dispatcher.getNumManifolds();
    for (int m = 0; m < n; ++m) {
      const btPersistentManifold* manifold = dispatcher.getManifoldByIndexInternal(m);
      const btCollisionObject* other = nullptr;
      if (manifold->getBody0() == pad) other = manifold->getBody1();
      if (manifold->getBody1() == pad) other = manifold->getBody0();
      if (other == nullptr) continue;
      for (int k = 0; k < manifold->getNumContacts(); ++k) f(other, manifold->getContactPoint(k));
    }
  }
};

World::World(const WorldConfig& config, const robots::RobotModel& robot)
    : impl_(std::make_unique<Impl>(config, robot)) {
  ValidateJointServoParams(config.servo);
  Impl& w = *impl_;
  w.collision_config.setPlaneConvexMultipointIterations(kMultipointIterations, kMultipointMinPoints);
  w.collision_config.setConvexConvexMultipointIterations(kMultipointIterations, kMultipointMinPoints);
  w.dynamics.setGravity(ToBt(config.physics.gravity_W_mps2));
  w.dynamics.getSolverInfo().m_numIterations = config.physics.solver_iterations;
  // Fixed order: ground, table, robot, objects.
  w.AddStatic(w.Own(std::make_unique<btStaticPlaneShape>(btVector3(0, 0, 1), 0.0)), btTransform::getIdentity(),
              config.physics.ground_friction);
  if (config.table) {
    const TableSpec& t = *config.table;
    w.AddStatic(w.Own(std::make_unique<btBoxShape>(ToBt(t.size_m / 2.0))), ToBt(TablePose(t)), t.friction);
  }
  w.BuildRobot();
  for (const ObjectSpec& o : config.objects) w.AddObject(o);
  // Hold every joint where it starts until a controller says otherwise.
  CommandBaseVelocity(Eigen::Vector3d::Zero());
  const Eigen::VectorXd q = arm_q();
  CommandArm(q, Eigen::VectorXd::Zero(q.size()));
  CommandGripperPosition(finger_open_m(), config.gripper.open_force_N);
}

World::~World() = default;

void World::Step() {
  if (!impl_->health.valid) return;
  // maxSubSteps = 0: exactly one step of dt_s, no interpolation.
  impl_->dynamics.stepSimulation(impl_->config.physics.dt_s, 0, impl_->config.physics.dt_s);
  ++impl_->steps;
  impl_->time_s = static_cast<double>(impl_->steps) * impl_->config.physics.dt_s;
  impl_->CheckHealth();
}

double World::time_s() const { return impl_->time_s; }
double World::dt_s() const { return impl_->config.physics.dt_s; }
const PhysicsHealth& World::health() const { return impl_->health; }
const WorldConfig& World::config() const { return impl_->config; }

void World::CommandBaseVelocity(const Eigen::Vector3d& v_W) {
  for (int k = 0; k < 3; ++k) {
    btMultiBodyJointMotor* m = impl_->motor[static_cast<std::size_t>(impl_->base_joints[k])];
    m->setVelocityTarget(v_W(k), kVelocityGain);
    m->setPositionTarget(0.0, 0.0);  // velocity control only
  }
}

void World::CommandArm(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  // The joint error decays with a time constant of dt / arm_position_gain, bounded by
  // the joint's effort (JointServoParams).
  const double position_gain = impl_->config.servo.arm_position_gain;
  for (std::size_t k = 0; k < impl_->arm_joints.size(); ++k) {
    btMultiBodyJointMotor* m = impl_->motor[static_cast<std::size_t>(impl_->arm_joints[k])];
    m->setPositionTarget(q(static_cast<Eigen::Index>(k)), position_gain);
    m->setVelocityTarget(qd(static_cast<Eigen::Index>(k)), kVelocityGain);
  }
}

void World::CommandGripper(double speed_mps, double max_force_N) {
  for (int f : impl_->finger_joints) {
    btMultiBodyJointMotor* m = impl_->motor[static_cast<std::size_t>(f)];
    m->setPositionTarget(0.0, 0.0);  // velocity control only
    m->setVelocityTarget(speed_mps, kVelocityGain);
  }
  impl_->gripper_force_N = max_force_N;
  impl_->gripper_closing = speed_mps < 0.0;
  impl_->gripper_hold_m.reset();
  impl_->ApplyGripperForceBound();
}

void World::CommandGripperPosition(double q_m, double max_force_N) {
  const double position_gain = impl_->config.servo.finger_position_gain;
  for (int f : impl_->finger_joints) {
    btMultiBodyJointMotor* m = impl_->motor[static_cast<std::size_t>(f)];
    m->setPositionTarget(q_m, position_gain);
    m->setVelocityTarget(0.0, kVelocityGain);
  }
  impl_->gripper_force_N = max_force_N;
  impl_->gripper_closing = false;
  impl_->gripper_hold_m = q_m;
  impl_->ApplyGripperForceBound();
}

bool World::gripper_closing() const { return impl_->gripper_closing; }

std::optional<double> World::gripper_hold_m() const { return impl_->gripper_hold_m; }

void World::SetGripForceScale(double scale) {
  impl_->grip_force_scale = scale;
  impl_->ApplyGripperForceBound();
}

void World::SetOdometryError(const Pose2& error, const Eigen::Vector3d& error_rate_W) {
  impl_->odometry_error = error;
  impl_->odometry_error_rate_W = error_rate_W;
}

void World::ApplyObjectForce(int index, const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& p_WP) {
  btRigidBody& body = impl_->Object(index);
  body.applyForce(ToBt(f_W_N), ToBt(p_WP) - body.getCenterOfMassPosition());
}

void World::ApplyObjectTorque(int index, const Eigen::Vector3d& tau_W_Nm) {
  impl_->Object(index).applyTorque(ToBt(tau_W_Nm));
}

double World::finger_open_m() const {
  return impl_->robot.joints[static_cast<std::size_t>(impl_->finger_joints[0])].upper;
}

Pose2 World::base_pose() const {
  const Pose2 p = impl_->TrueBasePose();
  const Pose2& e = impl_->odometry_error;
  return {p.x_m + e.x_m, p.y_m + e.y_m, p.yaw_rad + e.yaw_rad};
}

Pose2 World::true_base_pose() const { return impl_->TrueBasePose(); }

Eigen::Vector3d World::base_velocity() const {
  return Eigen::Vector3d(impl_->JointVel(impl_->base_joints[0]), impl_->JointVel(impl_->base_joints[1]),
                         impl_->JointVel(impl_->base_joints[2])) +
         impl_->odometry_error_rate_W;
}

Eigen::VectorXd World::arm_q() const {
  Eigen::VectorXd q(static_cast<Eigen::Index>(impl_->arm_joints.size()));
  for (Eigen::Index k = 0; k < q.size(); ++k) q(k) = impl_->JointPos(impl_->arm_joints[static_cast<std::size_t>(k)]);
  return q;
}

Eigen::VectorXd World::arm_qd() const {
  Eigen::VectorXd qd(static_cast<Eigen::Index>(impl_->arm_joints.size()));
  for (Eigen::Index k = 0; k < qd.size(); ++k) {
    qd(k) = impl_->JointVel(impl_->arm_joints[static_cast<std::size_t>(k)]);
  }
  return qd;
}

double World::finger_q_m(Finger finger) const { return impl_->JointPos(impl_->finger_joints[static_cast<int>(finger)]); }
double World::finger_qd_mps(Finger finger) const {
  return impl_->JointVel(impl_->finger_joints[static_cast<int>(finger)]);
}
const robots::ChainKinematics& World::arm() const { return *impl_->arm; }

double World::pad_force_N(Finger finger) const {
  double impulse = 0.0;
  impl_->ForEachPadContact(finger, [&](const btCollisionObject* other, const btManifoldPoint& pt) {
    if (btRigidBody::upcast(other) != nullptr) impulse += pt.getAppliedImpulse();
  });
  return impulse / impl_->config.physics.dt_s;
}

double World::MeasurePadForce_N(Finger finger) {
  const double noisy = pad_force_N(finger) + impl_->config.gripper.pressure_noise_N * impl_->pressure_noise.Gaussian();
  return std::max(0.0, noisy);
}

bool World::PadTouches(Finger finger, int index) const {
  const btCollisionObject* body = impl_->objects.at(static_cast<std::size_t>(index)).get();
  bool touches = false;
  impl_->ForEachPadContact(finger, [&](const btCollisionObject* other, const btManifoldPoint& pt) {
    if (other == body && pt.getDistance() < kPadTouchDistance_m) touches = true;
  });
  return touches;
}

int World::num_objects() const { return static_cast<int>(impl_->objects.size()); }
const ObjectSpec& World::object_spec(int index) const { return impl_->config.objects.at(static_cast<std::size_t>(index)); }
Eigen::Isometry3d World::X_WO(int index) const {
  return ToEigen(impl_->objects.at(static_cast<std::size_t>(index))->getWorldTransform());
}
Eigen::Isometry3d World::BelievedX_WO(int index) const {
  const Pose2 b = base_pose();
  const Pose2 t = true_base_pose();
  return ToIsometry(b) * ToIsometry(t).inverse() * X_WO(index);
}
Eigen::Vector3d World::object_velocity_mps(int index) const {
  return ToEigen(impl_->objects.at(static_cast<std::size_t>(index))->getLinearVelocity());
}
Eigen::Vector3d World::object_angular_velocity_radps(int index) const {
  return ToEigen(impl_->Object(index).getAngularVelocity());
}
Eigen::Isometry3d World::X_WL(const std::string& link) const { return impl_->LinkPose(impl_->robot.LinkIndex(link)); }
Eigen::Isometry3d World::X_WL(int link_index) const { return impl_->LinkPose(link_index); }
Eigen::Isometry3d World::X_WG() const { return impl_->LinkPose(impl_->grasp_link); }
Eigen::Isometry3d World::X_WC() const { return impl_->LinkPose(impl_->camera_link); }

double World::SupportHeight_m(const Eigen::Vector2d& p_xy) const {
  if (!impl_->config.table) return 0.0;
  const TableSpec& t = *impl_->config.table;
  const Eigen::Vector2d d = Eigen::Rotation2Dd(-t.yaw_rad) * (p_xy - t.center_xy_m);
  const bool over = std::abs(d.x()) <= t.size_m.x() / 2.0 && std::abs(d.y()) <= t.size_m.y() / 2.0;
  return over ? t.size_m.z() : 0.0;
}

RenderPrimitive ObjectPrimitive(const ObjectSpec& spec, const Eigen::Isometry3d& X_WO, int index) {
  RenderPrimitive p;
  p.shape = spec.shape == ObjectShape::kBox ? PrimitiveShape::kBox : PrimitiveShape::kCylinder;
  p.X_WG = X_WO;
  p.size_m = spec.shape == ObjectShape::kBox
                 ? spec.size_m
                 : Eigen::Vector3d(spec.size_m.x() / 2.0, spec.size_m.x() / 2.0, spec.size_m.z());
  p.rgb = spec.rgb;
  p.object = index;
  p.name = spec.name;
  return p;
}

RenderPrimitive MarkerPrimitive(const MarkerSpec& spec) {
  RenderPrimitive p;
  p.shape = PrimitiveShape::kCylinder;
  p.X_WG = Eigen::Translation3d(spec.center_xy_m.x(), spec.center_xy_m.y(), kMarkerThickness_m / 2.0);
  p.size_m = Eigen::Vector3d(spec.diameter_m / 2.0, spec.diameter_m / 2.0, kMarkerThickness_m);
  p.rgb = spec.rgb;
  p.name = "marker " + spec.name;
  return p;
}

void World::FillRenderScene(RenderScene* scene) const {
  scene->primitives.clear();
  RenderPrimitive ground;
  ground.shape = PrimitiveShape::kPlane;
  ground.size_m = Eigen::Vector3d(kGroundHalfSize_m, kGroundHalfSize_m, 0.0);
  ground.rgb = Eigen::Vector3f::Constant(kGroundGrey);
  ground.name = "ground";
  scene->primitives.push_back(ground);
  if (impl_->config.table) {
    const TableSpec& t = *impl_->config.table;
    RenderPrimitive table;
    table.shape = PrimitiveShape::kBox;
    table.X_WG = TablePose(t);
    table.size_m = t.size_m;
    table.rgb = t.rgb;
    table.name = "table";
    scene->primitives.push_back(table);
  }
  for (const MarkerSpec& m : impl_->config.markers) scene->primitives.push_back(MarkerPrimitive(m));
  const auto& links = impl_->robot.links;
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].visuals.empty()) continue;
    const Eigen::Isometry3d X_WL = impl_->LinkPose(static_cast<int>(i));
    for (const robots::Geometry& g : links[i].visuals) {
      RenderPrimitive p;
      switch (g.shape) {
        case robots::GeometryShape::kBox: p.shape = PrimitiveShape::kBox; break;
        case robots::GeometryShape::kCylinder: p.shape = PrimitiveShape::kCylinder; break;
        case robots::GeometryShape::kSphere: p.shape = PrimitiveShape::kSphere; break;
        case robots::GeometryShape::kMesh:
          p.shape = PrimitiveShape::kMesh;
          p.mesh_vertices = g.mesh_vertices;
          break;
      }
      p.X_WG = X_WL * g.X_LG;
      p.size_m = g.size_m;
      p.rgb = g.rgb;
      p.name = links[i].name;
      p.robot_link = true;
      scene->primitives.push_back(std::move(p));
    }
  }
  for (int i = 0; i < num_objects(); ++i) scene->primitives.push_back(ObjectPrimitive(object_spec(i), X_WO(i), i));
}

}  // namespace faultline::sim
