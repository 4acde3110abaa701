#pragma once
/// @file
/// A URDF <mesh> collision as a collision primitive both engines build: the
/// convex hull of its vertices, or their bounding box where the robot folder
/// asks for it (docs/toro.md, "Meshes").

#include <string>

#include <urdf_model/link.h>

#include "dcmstress/sim/sim_config.hpp"
#include "robot_description.hpp"

namespace dcmstress::sim {

/// The mesh's vertices (meshes.vertices[mesh.filename]) times the URDF's
/// scale, as a kHull primitive holding only the vertices of their convex hull
/// (Bullet's hull computer), or, for a link of meshes.box_links, as a kBox
/// primitive of their bounding box. X_owner_shape is the pose of the shape in
/// the <collision> frame. `where` (robot, link) starts messages.
/// @throws dcmstress::InputError naming the mesh file when its vertices were
///         not given or their hull has no volume (thinner than mesh::kMinThickness).
CollisionPrimitive mesh_collider(const urdf::Mesh& mesh, const std::string& link, const CollisionMeshes& meshes,
                                 const std::string& where);

}  // namespace dcmstress::sim
