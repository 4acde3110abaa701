// Mesh files: URDF filenames resolved (package:// through the package table, relative names
// against the URDF's folder, absolute and file:// names as they are), vertices read from STL,
// OBJ and DAE files written here (a COLLADA unit applied, its up axis ignored), and each error
// naming the file: unknown package, malformed package name, missing, too large, unreadable or
// empty file.

#include <catch2/catch.hpp>

#include <algorithm>

#include "../input_error_message.hpp"
#include "dcmstress/mesh/mesh_file.hpp"
#include "dcmstress/mesh/mesh_geometry.hpp"
#include "dcmstress/test/mesh_files.hpp"

using namespace dcmstress;
using Catch::Matchers::Contains;
using test::input_error_message;

namespace {

mesh::MeshPaths robot_paths() {
  mesh::MeshPaths paths;
  paths.urdf_folder = "robots/r/urdf";
  paths.packages = {{"r_description", "robots/r/pkg"}};
  paths.packages_source = "robots/r/robot.toml: [paths]";
  return paths;
}

/// A tetrahedron in mm with corners at the origin and at 1000, 2000 and 3000 mm on x, y and z; Z up.
constexpr const char* kTetrahedronDae = R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="millimeter" meter="0.001"/><up_axis>Z_UP</up_axis></asset>
  <library_geometries><geometry id="t" name="t"><mesh>
    <source id="t-pos"><float_array id="t-pos-array" count="12">0 0 0 1000 0 0 0 2000 0 0 0 3000</float_array>
      <technique_common><accessor source="#t-pos-array" count="4" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="t-vtx"><input semantic="POSITION" source="#t-pos"/></vertices>
    <triangles count="4"><input semantic="VERTEX" source="#t-vtx" offset="0"/><p>0 2 1 0 1 3 0 3 2 1 2 3</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n" name="n"><instance_geometry url="#t"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";

}  // namespace

TEST_CASE("URDF mesh filenames resolve through packages and the URDF's folder", "[mesh]") {
  const mesh::MeshPaths paths = robot_paths();
  CHECK(mesh::resolve_mesh_path("package://r_description/meshes/foot.stl", paths, "w") ==
        std::filesystem::path("robots/r/pkg/meshes/foot.stl"));
  CHECK(mesh::resolve_mesh_path("meshes/foot.obj", paths, "w") ==
        std::filesystem::path("robots/r/urdf/meshes/foot.obj"));
  CHECK(mesh::resolve_mesh_path("../foot.obj", paths, "w") == std::filesystem::path("robots/r/urdf/../foot.obj"));
  CHECK(mesh::resolve_mesh_path("/abs/foot.dae", paths, "w") == std::filesystem::path("/abs/foot.dae"));
  CHECK(mesh::resolve_mesh_path("file:///abs/foot.dae", paths, "w") == std::filesystem::path("/abs/foot.dae"));
}

TEST_CASE("bad mesh filenames are located errors", "[mesh]") {
  const mesh::MeshPaths paths = robot_paths();
  CHECK_THAT(input_error_message(
                 [&] { mesh::resolve_mesh_path("package://other/foot.stl", paths, "toro.urdf: link 'x'"); }),
             Contains("toro.urdf: link 'x'") && Contains("package 'other'") &&
                 Contains("is not in robots/r/robot.toml: [paths]") && Contains("listed: r_description"));
  CHECK_THAT(input_error_message([&] { mesh::resolve_mesh_path("package://r_description", paths, "w"); }),
             Contains("is not package://NAME/PATH"));
  CHECK_THAT(input_error_message([&] { mesh::resolve_mesh_path("package:///foot.stl", paths, "w"); }),
             Contains("is not package://NAME/PATH"));
  CHECK_THAT(input_error_message([&] { mesh::resolve_mesh_path("", paths, "w"); }), Contains("has no filename"));
}

TEST_CASE("STL, OBJ and DAE files give their vertices", "[mesh]") {
  const test::TempFolder folder("dcmstress-mesh-file");
  const Eigen::Vector3d size(0.19, 0.095, 0.05);
  const Eigen::Vector3d center(0.04, 0.0, -0.055);
  test::write_box_stl(folder.path() / "box.stl", size, center);
  test::write_box_obj(folder.path() / "box.obj", size, center);
  for (const char* name : {"box.stl", "box.obj"}) {
    CAPTURE(name);
    const std::vector<Eigen::Vector3d> vertices = mesh::read_mesh_vertices(folder.path() / name, "w");
    REQUIRE(vertices.size() >= 8);
    const test::BoxMesh box(size, center);
    for (const Eigen::Vector3d& p : vertices) {
      CHECK(std::any_of(box.corners.begin(), box.corners.end(), [&](const auto& c) { return (c - p).norm() < 1e-6; }));
    }
    const mesh::BoundingBox bounds = mesh::bounding_box(vertices);
    CHECK(bounds.size.isApprox(size, 1e-6));
    CHECK(bounds.center.isApprox(center, 1e-6));
  }
  test::write_text(folder.path() / "tetrahedron.dae", kTetrahedronDae);
  const mesh::BoundingBox tetrahedron =
      mesh::bounding_box(mesh::read_mesh_vertices(folder.path() / "tetrahedron.dae", "w"));
  CHECK(tetrahedron.size.isApprox(Eigen::Vector3d(1.0, 2.0, 3.0), 1e-6));  // unit applied, z still up
}

TEST_CASE("missing, unreadable and empty mesh files are errors naming the file", "[mesh]") {
  const test::TempFolder folder("dcmstress-mesh-errors");
  const std::filesystem::path missing = folder.path() / "missing.stl";
  CHECK_THAT(input_error_message([&] { mesh::read_mesh_vertices(missing, "toro.urdf: link 'l_foot'"); }),
             Contains("toro.urdf: link 'l_foot': mesh file " + missing.string() + ": no such file"));
  test::write_text(folder.path() / "junk.stl", "this is not a mesh\n");
  CHECK_THAT(input_error_message([&] { mesh::read_mesh_vertices(folder.path() / "junk.stl", "w"); }),
             Contains("junk.stl: cannot read it") && Contains("allowed: STL, OBJ, DAE"));
  CHECK_THAT(input_error_message([&] { mesh::read_mesh_vertices(folder.path(), "w"); }), Contains(": no such file"));
  test::write_text(folder.path() / "huge.stl", "solid huge\n");
  std::filesystem::resize_file(folder.path() / "huge.stl", mesh::kMaxMeshBytes + 1);  // sparse
  CHECK_THAT(input_error_message([&] { mesh::read_mesh_vertices(folder.path() / "huge.stl", "w"); }),
             Contains("huge.stl: 67108865 bytes (allowed: at most 67108864 bytes)"));
  test::write_text(folder.path() / "empty.stl", "solid empty\nendsolid empty\n");
  CHECK_THAT(input_error_message([&] { mesh::read_mesh_vertices(folder.path() / "empty.stl", "w"); }),
             Contains("empty.stl: has no vertices"));
}
