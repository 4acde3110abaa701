#pragma once
/// @file
/// Mesh files of URDF <mesh> collisions: the filename attribute resolved to a
/// file, and the file's vertices read with assimp (STL, OBJ, DAE and the other
/// formats assimp reads).

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace dcmstress::mesh {

/// The largest mesh file read (64 MiB), checked before assimp reads it.
inline constexpr std::uintmax_t kMaxMeshBytes = 64u << 20;

/// Where the mesh filenames of one URDF are found.
struct MeshPaths {
  std::filesystem::path urdf_folder;  ///< relative filenames are resolved against it
  /// package name -> its folder, for package://NAME/rest
  std::map<std::string, std::filesystem::path, std::less<>> packages;
  std::string packages_source;  ///< where the package table comes from, for messages ("robot.toml: [paths]")
};

/// The file a URDF <mesh filename="..."> names: `package://NAME/rest` is
/// `packages[NAME]/rest`, `file://PATH` and absolute names are themselves,
/// any other name is relative to the URDF's folder. `where` starts messages.
/// @throws dcmstress::InputError for an empty name, a package:// name without
///         a package or a path, or a package the table does not list.
std::filesystem::path resolve_mesh_path(std::string_view filename, const MeshPaths& paths, const std::string& where);

/// The vertex positions of every mesh of the file, each moved by the
/// transforms of the file's node hierarchy (a COLLADA unit scale included;
/// COLLADA's up axis is ignored, as URDF tools do: the file's coordinates are
/// the link's). In the file's units, before the URDF's scale. `where` starts
/// messages.
/// @throws dcmstress::InputError naming the file for a missing file, one
///         larger than kMaxMeshBytes, one assimp cannot read, or one without
///         vertices.
std::vector<Eigen::Vector3d> read_mesh_vertices(const std::filesystem::path& file, const std::string& where);

}  // namespace dcmstress::mesh
