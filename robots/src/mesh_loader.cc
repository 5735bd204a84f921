#include "mesh_loader.h"

#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace faultline::robots::internal {
namespace {

void Collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
             std::vector<Eigen::Vector3f>* out) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned m = 0; m < node.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines left after triangulation
      for (unsigned k = 0; k < 3; ++k) {
        const aiVector3D v = transform * mesh.mVertices[face.mIndices[k]];
        out->emplace_back(v.x, v.y, v.z);
      }
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) Collect(scene, *node.mChildren[c], transform, out);
}

}  // namespace

std::vector<Eigen::Vector3f> LoadMeshTriangles(const std::string& path) {
  Assimp::Importer importer;
  // DAE files declare their up axis and units; assimp applies them to the root node.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw std::runtime_error("cannot read mesh '" + path + "': " + importer.GetErrorString());
  }
  std::vector<Eigen::Vector3f> triangles;
  Collect(*scene, *scene->mRootNode, aiMatrix4x4(), &triangles);
  if (triangles.empty()) throw std::runtime_error("mesh '" + path + "' has no triangles");
  return triangles;
}

}  // namespace faultline::robots::internal
