#include "dcmstress/input_error.hpp"
#include "dcmstress/mesh/mesh_file.hpp"

namespace dcmstress::mesh {
namespace {

constexpr std::string_view kPackageScheme = "package://";
constexpr std::string_view kFileScheme = "file://";

std::string package_list(const MeshPaths& paths) {
  if (paths.packages.empty()) return "none";
  std::string names;
  for (const auto& [name, folder] : paths.packages) names += (names.empty() ? "" : ", ") + name;
  return names;
}

}  // namespace

std::filesystem::path resolve_mesh_path(std::string_view filename, const MeshPaths& paths, const std::string& where) {
  if (filename.empty()) throw InputError(where + ": the <mesh> has no filename");
  if (filename.starts_with(kPackageScheme)) {
    const std::string_view rest = filename.substr(kPackageScheme.size());
    const std::size_t slash = rest.find('/');
    if (slash == 0 || slash == std::string_view::npos || slash + 1 == rest.size()) {
      throw InputError(where + ": '" + std::string(filename) +
                       "' is not package://NAME/PATH (a package name, a slash, a path in the package)");
    }
    const std::string_view name = rest.substr(0, slash);
    const auto it = paths.packages.find(name);
    if (it == paths.packages.end()) {
      throw InputError(where + ": package '" + std::string(name) + "' of '" + std::string(filename) + "' is not in " +
                       paths.packages_source + " (listed: " + package_list(paths) + ")");
    }
    return it->second / std::filesystem::path(rest.substr(slash + 1));
  }
  if (filename.starts_with(kFileScheme)) return std::filesystem::path(filename.substr(kFileScheme.size()));
  const std::filesystem::path path(filename);
  return path.is_absolute() ? path : paths.urdf_folder / path;
}

}  // namespace dcmstress::mesh
