#include "mesh_collider.hpp"

#include <algorithm>
#include <sstream>

#include <LinearMath/btConvexHullComputer.h>

#include "dcmstress/input_error.hpp"
#include "dcmstress/mesh/mesh_geometry.hpp"

namespace dcmstress::sim {

CollisionPrimitive mesh_collider(const urdf::Mesh& mesh, const std::string& link, const CollisionMeshes& meshes,
                                 const std::string& where) {
  const std::string named = where + " mesh '" + mesh.filename + "'";
  const auto it = meshes.vertices.find(mesh.filename);
  if (it == meshes.vertices.end() || !it->second || it->second->empty()) {
    throw InputError(named + ": its vertices were not given (a URDF with meshes is loaded from a robot folder)");
  }
  const std::vector<Eigen::Vector3d> vertices =
      mesh::scaled(*it->second, Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z));
  const double thickness = mesh::thickness(vertices);
  if (!(thickness >= mesh::kMinThickness)) {
    std::ostringstream msg;
    msg << named << ": its convex hull has no volume (" << thickness << " m thick, scale " << mesh.scale.x << " "
        << mesh.scale.y << " " << mesh.scale.z << "; allowed: at least " << mesh::kMinThickness << " m)";
    throw InputError(msg.str());
  }
  CollisionPrimitive c;
  if (std::find(meshes.box_links.begin(), meshes.box_links.end(), link) != meshes.box_links.end()) {
    const mesh::BoundingBox box = mesh::bounding_box(vertices);
    c.kind = CollisionPrimitive::Kind::kBox;
    c.size = box.size;
    c.X_owner_shape.translation() = box.center;
    return c;
  }
  btConvexHullComputer hull;
  hull.compute(vertices.front().data(), static_cast<int>(sizeof(Eigen::Vector3d)), static_cast<int>(vertices.size()),
               0.0, 0.0);
  c.kind = CollisionPrimitive::Kind::kHull;
  c.vertices.reserve(static_cast<std::size_t>(hull.vertices.size()));
  for (int k = 0; k < hull.vertices.size(); ++k) {
    c.vertices.emplace_back(hull.vertices[k].x(), hull.vertices[k].y(), hull.vertices[k].z());
  }
  return c;
}

}  // namespace dcmstress::sim
