#include "collision_meshes.hpp"

#include <algorithm>
#include <memory>
#include <sstream>

#include "dcmstress/input_error.hpp"
#include "dcmstress/mesh/mesh_file.hpp"
#include "dcmstress/mesh/mesh_geometry.hpp"

namespace dcmstress::robot {
namespace {

bool has_mesh(const urdf::Link& link) {
  return std::any_of(link.collision_array.begin(), link.collision_array.end(),
                     [](const auto& c) { return c && c->geometry && c->geometry->type == urdf::Geometry::MESH; });
}

std::vector<std::string> box_links(const urdf::ModelInterface& urdf, const RobotConfig& config) {
  if (config.meshes.box_non_feet) {
    std::vector<std::string> links;
    for (const auto& [name, link] : urdf.links_) {
      if (name != config.feet.left.link && name != config.feet.right.link && has_mesh(*link)) links.push_back(name);
    }
    return links;
  }
  for (const std::string& name : config.meshes.box_links) {
    const urdf::LinkConstSharedPtr link = urdf.getLink(name);
    if (!link)
      throw InputError(config.meshes.boxes_where + ": the URDF " + config.urdf.string() + " has no link '" + name +
                       "'");
    if (!has_mesh(*link)) {
      throw InputError(config.meshes.boxes_where + ": link '" + name + "' of the URDF " + config.urdf.string() +
                       " has no <mesh> collision (allowed: links with meshes)");
    }
  }
  return config.meshes.box_links;
}

}  // namespace

void load_collision_meshes(const urdf::ModelInterface& urdf, RobotConfig& config) {
  mesh::MeshPaths paths;
  paths.urdf_folder = config.urdf.parent_path();
  paths.packages = config.meshes.packages;
  paths.packages_source = config.file.string() + ": [paths]";
  sim::CollisionMeshes& out = config.sim.meshes;
  out.vertices.clear();
  for (const auto& [name, link] : urdf.links_) {
    for (const urdf::CollisionSharedPtr& collision : link->collision_array) {
      if (!collision || !collision->geometry || collision->geometry->type != urdf::Geometry::MESH) continue;
      const auto& m = static_cast<const urdf::Mesh&>(*collision->geometry);
      const std::string where = config.urdf.string() + ": link '" + name + "' <collision> mesh '" + m.filename + "'";
      auto it = out.vertices.find(m.filename);
      if (it == out.vertices.end()) {
        const std::filesystem::path file = mesh::resolve_mesh_path(m.filename, paths, where);
        auto vertices = std::make_shared<const std::vector<Eigen::Vector3d>>(mesh::read_mesh_vertices(file, where));
        it = out.vertices.emplace(m.filename, std::move(vertices)).first;
      }
      const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
      const double thickness = mesh::thickness(mesh::scaled(*it->second, scale));
      if (!(thickness >= mesh::kMinThickness)) {
        std::ostringstream msg;
        msg << where << ": its convex hull has no volume at scale " << scale.transpose() << " (" << thickness
            << " m thick; allowed: at least " << mesh::kMinThickness << " m)";
        throw InputError(msg.str());
      }
    }
  }
  out.box_links = box_links(urdf, config);
}

}  // namespace dcmstress::robot
