#pragma once
/// @file
/// Test support: mesh files written by the tests (a box as ASCII STL or OBJ),
/// and a copy of robots/toro whose feet collide as such meshes. Header only.

#include <unistd.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

namespace dcmstress::test {

/// The 8 corners of a box of edge lengths `size` centred at `center`, and its
/// 12 triangles (corner indices).
struct BoxMesh {
  std::array<Eigen::Vector3d, 8> corners;
  static constexpr std::array<std::array<int, 3>, 12> kTriangles{{{0, 2, 1},
                                                                  {1, 2, 3},
                                                                  {4, 5, 6},
                                                                  {5, 7, 6},
                                                                  {0, 1, 4},
                                                                  {1, 5, 4},
                                                                  {2, 6, 3},
                                                                  {3, 6, 7},
                                                                  {0, 4, 2},
                                                                  {2, 4, 6},
                                                                  {1, 3, 5},
                                                                  {3, 7, 5}}};
  BoxMesh(const Eigen::Vector3d& size, const Eigen::Vector3d& center) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d sign((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
      corners[k] = center + 0.5 * sign.cwiseProduct(size);
    }
  }
};

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A box as an ASCII STL file.
inline void write_box_stl(const std::filesystem::path& file, const Eigen::Vector3d& size,
                          const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  const BoxMesh box(size, center);
  std::ostringstream stl;
  stl.precision(17);
  stl << "solid box\n";
  for (const auto& t : BoxMesh::kTriangles) {
    stl << "facet normal 0 0 0\nouter loop\n";
    for (const int k : t)
      stl << "vertex " << box.corners[k].x() << " " << box.corners[k].y() << " " << box.corners[k].z() << "\n";
    stl << "endloop\nendfacet\n";
  }
  stl << "endsolid box\n";
  write_text(file, stl.str());
}

/// A box as a Wavefront OBJ file.
inline void write_box_obj(const std::filesystem::path& file, const Eigen::Vector3d& size,
                          const Eigen::Vector3d& center = Eigen::Vector3d::Zero()) {
  const BoxMesh box(size, center);
  std::ostringstream obj;
  obj.precision(17);
  for (const Eigen::Vector3d& p : box.corners) obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (const auto& t : BoxMesh::kTriangles) obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  write_text(file, obj.str());
}

/// A fresh empty folder under the system's temporary folder, removed with the object.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// robots/toro's foot collision, as its URDF writes it (both feet).
inline constexpr const char* kToroFootCollision =
    "<collision>\n      <origin xyz=\"0.04 0 -0.055\" rpy=\"0 0 0\"/>\n      <geometry><box size=\"0.19 0.095 0.05\"/></geometry>";

/// `urdf` with the geometry of its first foot collision that is still
/// TORO's box (l_foot, then r_foot) replaced by `geometry`.
inline std::string with_foot_geometry(std::string urdf, const std::string& geometry) {
  const std::size_t at = urdf.find(kToroFootCollision);
  if (at == std::string::npos) throw std::runtime_error("toro.urdf: the foot collision was not found");
  const std::string box = "<geometry><box size=\"0.19 0.095 0.05\"/></geometry>";
  const std::size_t g = urdf.find(box, at);
  return urdf.replace(g, box.size(), geometry);
}

/// A copy of robots/toro in `folder` whose feet collide as meshes of their
/// boxes: l_foot package://toro_meshes/foot_mm.stl (in mm, scale 0.001),
/// r_foot meshes/foot.obj (relative to the URDF); robot.toml gets
/// [paths] toro_meshes = "meshes" and `extra_toml` at its end.
inline void write_mesh_foot_toro(const std::filesystem::path& folder, const std::filesystem::path& toro,
                                 const std::string& extra_toml = "") {
  const Eigen::Vector3d size(0.19, 0.095, 0.05);
  write_box_stl(folder / "meshes" / "foot_mm.stl", 1000.0 * size);
  write_box_obj(folder / "meshes" / "foot.obj", size);
  std::string urdf = read_text(toro / "toro.urdf");
  urdf = with_foot_geometry(urdf, "<geometry><mesh filename=\"package://toro_meshes/foot_mm.stl\" "
                                  "scale=\"0.001 0.001 0.001\"/></geometry>");
  urdf = with_foot_geometry(urdf, "<geometry><mesh filename=\"meshes/foot.obj\"/></geometry>");
  write_text(folder / "toro.urdf", urdf);
  write_text(folder / "robot.toml",
             read_text(toro / "robot.toml") + "\n[paths]\ntoro_meshes = \"meshes\"\n" + extra_toml);
}

}  // namespace dcmstress::test
