// A robot folder whose feet collide as meshes (a copy of robots/toro, written here): the meshes
// are read into the simulator's configuration, [meshes] boxes names bounding-box links, and
// every error names robot.toml or the URDF, the link and the file: a missing package folder,
// an unknown package, a missing mesh file, a mesh without volume at its scale, a sole polygon
// the mesh does not hold, two foot collisions, and bad [meshes] boxes values.

#include <catch2/catch.hpp>

#include <string>

#include "../input_error_message.hpp"
#include "dcmstress/robot/robot_assets.hpp"
#include "dcmstress/test/mesh_files.hpp"
#include "dcmstress/test/toro.hpp"

using namespace dcmstress;
using Catch::Matchers::Contains;
using test::input_error_message;

namespace {

/// The copy's URDF with `from` replaced by `to`.
void edit_urdf(const std::filesystem::path& folder, const std::string& from, const std::string& to) {
  std::string urdf = test::read_text(folder / "toro.urdf");
  const std::size_t at = urdf.find(from);
  REQUIRE(at != std::string::npos);
  test::write_text(folder / "toro.urdf", urdf.replace(at, from.size(), to));
}

std::string load_error(const std::filesystem::path& folder) {
  return input_error_message([&] { robot::load_robot_assets(folder); });
}

}  // namespace

TEST_CASE("mesh feet are read into the simulator's configuration", "[robot][mesh]") {
  const test::TempFolder folder("dcmstress-robot-meshes");
  test::write_mesh_foot_toro(folder.path(), test::toro_folder());
  const robot::RobotAssets robot = robot::load_robot_assets(folder.path());
  const sim::CollisionMeshes& meshes = robot.config.sim.meshes;
  REQUIRE(meshes.vertices.size() == 2);
  CHECK(meshes.vertices.at("package://toro_meshes/foot_mm.stl")->size() >= 8);
  CHECK(meshes.vertices.at("meshes/foot.obj")->size() >= 8);
  CHECK(meshes.box_links.empty());
  CHECK(robot.config.meshes.packages.at("toro_meshes") == folder.path() / "meshes");
}

TEST_CASE("[meshes] boxes names the links that collide as bounding boxes", "[robot][mesh]") {
  const test::TempFolder folder("dcmstress-robot-mesh-boxes");
  test::write_mesh_foot_toro(folder.path(), test::toro_folder(), "[meshes]\nboxes = [\"l_foot\"]\n");
  CHECK(robot::load_robot_assets(folder.path()).config.sim.meshes.box_links == std::vector<std::string>{"l_foot"});

  test::write_mesh_foot_toro(folder.path(), test::toro_folder(), "[meshes]\nboxes = \"non-feet\"\n");
  CHECK(robot::load_robot_assets(folder.path()).config.sim.meshes.box_links.empty());  // only the feet have meshes
  // A mesh on the left hip's first link too: "non-feet" names it, and only it.
  test::write_box_obj(folder.path() / "meshes" / "hip.obj", Eigen::Vector3d(0.1, 0.07, 0.14));
  edit_urdf(folder.path(), "<geometry><box size=\"0.1 0.07 0.14\"/></geometry>\n    </collision>",
            "<geometry><mesh filename=\"meshes/hip.obj\"/></geometry>\n    </collision>");
  CHECK(robot::load_robot_assets(folder.path()).config.sim.meshes.box_links ==
        std::vector<std::string>{"l_hip_roll_link"});

  test::write_mesh_foot_toro(folder.path(), test::toro_folder(), "[meshes]\nboxes = [\"nosuch\"]\n");
  CHECK_THAT(load_error(folder.path()),
             Contains("robot.toml:") && Contains("meshes.boxes") && Contains("has no link 'nosuch'"));
  test::write_mesh_foot_toro(folder.path(), test::toro_folder(), "[meshes]\nboxes = [\"torso\"]\n");
  CHECK_THAT(load_error(folder.path()),
             Contains("meshes.boxes") && Contains("link 'torso'") && Contains("has no <mesh> collision"));
  test::write_mesh_foot_toro(folder.path(), test::toro_folder(), "[meshes]\nboxes = \"all\"\n");
  CHECK_THAT(load_error(folder.path()), Contains("meshes.boxes") && Contains("'all' is not allowed"));
}

TEST_CASE("mesh errors name robot.toml or the URDF, the link and the file", "[robot][mesh]") {
  const test::TempFolder folder("dcmstress-robot-mesh-errors");
  const std::filesystem::path& dir = folder.path();

  test::write_mesh_foot_toro(dir, test::toro_folder());
  std::filesystem::remove_all(dir / "meshes");
  CHECK_THAT(load_error(dir), Contains("robot.toml:") && Contains("paths.toro_meshes") && Contains("no such folder"));

  test::write_mesh_foot_toro(dir, test::toro_folder());
  edit_urdf(dir, "package://toro_meshes/", "package://other/");
  CHECK_THAT(load_error(dir),
             Contains("toro.urdf: link 'l_foot'") && Contains("package 'other'") && Contains("robot.toml: [paths]"));

  test::write_mesh_foot_toro(dir, test::toro_folder());
  std::filesystem::remove(dir / "meshes" / "foot.obj");
  CHECK_THAT(load_error(dir),
             Contains("toro.urdf: link 'r_foot'") && Contains("meshes/foot.obj") && Contains("no such file"));

  test::write_mesh_foot_toro(dir, test::toro_folder());
  edit_urdf(dir, "meshes/foot.obj\"/>", "meshes/foot.obj\" scale=\"1 1 0\"/>");
  CHECK_THAT(load_error(dir),
             Contains("toro.urdf: link 'r_foot'") && Contains("'meshes/foot.obj'") && Contains("has no volume"));

  test::write_mesh_foot_toro(dir, test::toro_folder());
  test::write_box_obj(dir / "meshes" / "foot.obj", Eigen::Vector3d(0.19, 0.095, 0.05), Eigen::Vector3d(0, 0, 0.02));
  CHECK_THAT(load_error(dir),
             Contains("robot.toml: feet.right.polygon") && Contains("mesh's convex hull") && Contains("link 'r_foot'"));

  test::write_mesh_foot_toro(dir, test::toro_folder());
  edit_urdf(dir, "<geometry><mesh filename=\"meshes/foot.obj\"/></geometry>",
            "<geometry><mesh filename=\"meshes/foot.obj\"/></geometry></collision><collision>"
            "<geometry><sphere radius=\"0.01\"/></geometry>");
  CHECK_THAT(load_error(dir),
             Contains("feet.right.link") && Contains("link 'r_foot'") && Contains("has 2 <collision> elements"));
}
