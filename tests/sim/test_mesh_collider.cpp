// URDF <mesh> collisions as collision primitives: the convex hull of the scaled vertices (the
// inner points dropped), the bounding box where asked, placed by the <collision> origin, and
// the errors (vertices not given, a hull without volume) naming the link and the file.

#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <string>

#include "robot_description.hpp"
#include "urdf_fixture.hpp"

using namespace dcmstress::sim;
using Catch::Matchers::Contains;
using dcmstress::sim::test::input_error_message;
using dcmstress::sim::test::parse_urdf;

namespace {

/// A one-link robot whose collision is `mesh` (a <mesh .../> element) at xyz 0.1 0 0.
std::string mesh_robot(const std::string& mesh) {
  return R"(<robot name="probe"><link name="pelvis"><inertial><mass value="1"/>
    <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
    <collision><origin xyz="0.1 0 0"/><geometry>)" +
         mesh + "</geometry></collision></link></robot>";
}

/// The corners of the box [0, 2] x [0, 4] x [0, 6] and its centre, an inner point.
CollisionMeshes box_with_centre() {
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>();
  for (int k = 0; k < 8; ++k) vertices->emplace_back((k & 1) ? 2.0 : 0.0, (k & 2) ? 4.0 : 0.0, (k & 4) ? 6.0 : 0.0);
  vertices->emplace_back(1.0, 2.0, 3.0);
  CollisionMeshes meshes;
  meshes.vertices["box.stl"] = vertices;
  return meshes;
}

bool contains(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& p) {
  return std::any_of(points.begin(), points.end(), [&](const Eigen::Vector3d& q) { return (q - p).norm() < 1e-12; });
}

}  // namespace

TEST_CASE("a mesh collides as the convex hull of its scaled vertices", "[sim][mesh]") {
  const auto urdf = parse_urdf(mesh_robot(R"(<mesh filename="box.stl" scale="0.5 0.25 0.1"/>)"));
  const RobotDescription robot = describe_robot(*urdf, box_with_centre());
  const std::vector<CollisionPrimitive>& shapes = robot.link_collisions.at("pelvis");
  REQUIRE(shapes.size() == 1);
  CHECK(shapes[0].kind == CollisionPrimitive::Kind::kHull);
  CHECK(shapes[0].X_owner_shape.translation().isApprox(Eigen::Vector3d(0.1, 0.0, 0.0)));
  REQUIRE(shapes[0].vertices.size() == 8);  // the centre is not a hull vertex
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1) ? 1.0 : 0.0, (k & 2) ? 1.0 : 0.0, (k & 4) ? 0.6 : 0.0);
    CHECK(contains(shapes[0].vertices, corner));
  }
  REQUIRE(robot.segments[0].shapes.size() == 1);
  CHECK(robot.segments[0].shapes[0].kind == CollisionPrimitive::Kind::kHull);
}

TEST_CASE("a mesh of a box link collides as its bounding box", "[sim][mesh]") {
  const auto urdf = parse_urdf(mesh_robot(R"(<mesh filename="box.stl" scale="0.5 0.25 0.1"/>)"));
  CollisionMeshes meshes = box_with_centre();
  meshes.box_links = {"pelvis"};
  const RobotDescription robot = describe_robot(*urdf, meshes);
  const CollisionPrimitive& box = robot.link_collisions.at("pelvis").at(0);
  CHECK(box.kind == CollisionPrimitive::Kind::kBox);
  CHECK(box.size.isApprox(Eigen::Vector3d(1.0, 1.0, 0.6)));
  CHECK(box.X_owner_shape.translation().isApprox(Eigen::Vector3d(0.1 + 0.5, 0.5, 0.3)));
}

TEST_CASE("mesh errors name the link and the file", "[sim][mesh]") {
  const auto missing = parse_urdf(mesh_robot(R"(<mesh filename="other.stl"/>)"));
  CHECK_THAT(input_error_message([&] { describe_robot(*missing, box_with_centre()); }),
             Contains("link 'pelvis'") && Contains("'other.stl'") && Contains("were not given"));
  const auto flat = parse_urdf(mesh_robot(R"(<mesh filename="box.stl" scale="1 1 0"/>)"));
  CHECK_THAT(input_error_message([&] { describe_robot(*flat, box_with_centre()); }),
             Contains("link 'pelvis'") && Contains("'box.stl'") && Contains("no volume"));
}
