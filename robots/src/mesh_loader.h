#pragma once
// assimp mesh import, private to the robots module.
#include <string>
#include <vector>

#include <Eigen/Core>

namespace faultline::robots::internal {

/// Every triangle of every mesh in the file, with node transforms applied, in the
/// file's units. Throws std::runtime_error naming the file on failure or when the
/// file holds no triangles.
std::vector<Eigen::Vector3f> LoadMeshTriangles(const std::string& path);

}  // namespace faultline::robots::internal
