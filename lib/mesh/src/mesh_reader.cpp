#include <cstdint>
#include <string>
#include <system_error>

#include <assimp/Importer.hpp>
#include <assimp/config.h>
#include <assimp/scene.h>

#include "dcmstress/input_error.hpp"
#include "dcmstress/mesh/mesh_file.hpp"

namespace dcmstress::mesh {
namespace {

void collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& X_file_parent,
             std::vector<Eigen::Vector3d>& out) {
  const aiMatrix4x4 X_file_node = X_file_parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = X_file_node * mesh.mVertices[v];
      out.emplace_back(p.x, p.y, p.z);
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) collect(scene, *node.mChildren[c], X_file_node, out);
}

}  // namespace

std::vector<Eigen::Vector3d> read_mesh_vertices(const std::filesystem::path& file, const std::string& where) {
  const std::string name = where + ": mesh file " + file.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw InputError(name + ": no such file");
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec || bytes > kMaxMeshBytes) {
    throw InputError(name + ": " + (ec ? "cannot read its size" : std::to_string(bytes) + " bytes") +
                     " (allowed: at most " + std::to_string(kMaxMeshBytes) + " bytes)");
  }
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  const aiScene* scene = importer.ReadFile(file.string(), 0);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    throw InputError(name + ": cannot read it (" + importer.GetErrorString() + "; allowed: STL, OBJ, DAE)");
  }
  std::vector<Eigen::Vector3d> vertices;
  collect(*scene, *scene->mRootNode, aiMatrix4x4(), vertices);
  if (vertices.empty()) throw InputError(name + ": has no vertices");
  for (const Eigen::Vector3d& p : vertices) {
    if (!p.allFinite()) throw InputError(name + ": has a vertex that is not a finite number");
  }
  return vertices;
}

}  // namespace dcmstress::mesh
