#pragma once
/// @file
/// A renderer-neutral description of what the camera can see: coloured primitives
/// with world poses. The world (Bullet) fills it each camera tick; the OSMesa
/// camera draws it. Keeps Bullet out of the renderer and the renderer testable
/// on hand-built scenes.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace faultline::sim {

enum class PrimitiveShape { kBox, kCylinder, kSphere, kPlane, kMesh };

/// One drawable. Geometry is expressed in the primitive's frame G, posed by X_WG.
struct RenderPrimitive {
  PrimitiveShape shape = PrimitiveShape::kBox;
  Eigen::Isometry3d X_WG = Eigen::Isometry3d::Identity();
  /// kBox: full side lengths; kCylinder: (radius, radius, length along G's z);
  /// kSphere: (radius, -, -); kPlane: (half-size x, half-size y, -) in G's xy plane;
  /// kMesh: per-axis scale.  [m]
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();
  Eigen::Vector3f rgb = Eigen::Vector3f(0.7f, 0.7f, 0.7f);  ///< linear colour in [0, 1]
  /// kMesh only: triangle soup in G (3 vertices per triangle) [m, before scale].
  std::vector<Eigen::Vector3f> mesh_vertices;
  int object = -1;      ///< scenario object index, or -1 for robot, ground, table, markers
  bool robot_link = false;  ///< part of the robot (the self filter renders these alone)
  std::string name;     ///< link or object name, for debugging output
};

struct RenderScene {
  std::vector<RenderPrimitive> primitives;
};

}  // namespace faultline::sim
