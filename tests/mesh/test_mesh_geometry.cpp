// Mesh geometry against values worked out by hand: the URDF scale, the thickness of the hull
// (a box's least edge; 0 for coplanar, collinear and single points), the bounding box, the
// footprint of a box's bottom face, and distances to a polygon.

#include <catch2/catch.hpp>

#include "dcmstress/mesh/mesh_geometry.hpp"

using namespace dcmstress;

namespace {

std::vector<Eigen::Vector3d> box_corners(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  std::vector<Eigen::Vector3d> corners;
  for (int k = 0; k < 8; ++k) {
    corners.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
  }
  return corners;
}

}  // namespace

TEST_CASE("the URDF scale multiplies each axis", "[mesh]") {
  const auto v = mesh::scaled({Eigen::Vector3d(1.0, 2.0, 3.0)}, Eigen::Vector3d(0.5, 0.25, -2.0));
  REQUIRE(v.size() == 1);
  CHECK(v[0].isApprox(Eigen::Vector3d(0.5, 0.5, -6.0)));
}

TEST_CASE("thickness: a box's least edge, zero without volume", "[mesh]") {
  CHECK(mesh::thickness(box_corners(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.19, 0.095, 0.05))) ==
        Approx(0.05).epsilon(1e-9));
  CHECK(mesh::thickness(box_corners(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1.0, 2.0, 0.0))) ==
        Approx(0.0).margin(1e-12));
  CHECK(mesh::thickness({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2)}) ==
        Approx(0.0).margin(1e-12));
  CHECK(mesh::thickness({Eigen::Vector3d(1, 2, 3)}) == 0.0);
}

TEST_CASE("bounding box and the footprint of a box's bottom face", "[mesh]") {
  auto corners = box_corners(Eigen::Vector3d(-0.1, -0.05, -0.08), Eigen::Vector3d(0.2, 0.05, -0.03));
  corners.emplace_back(0.0, 0.0, -0.05);  // inside
  const mesh::BoundingBox box = mesh::bounding_box(corners);
  CHECK(box.center.isApprox(Eigen::Vector3d(0.05, 0.0, -0.055)));
  CHECK(box.size.isApprox(Eigen::Vector3d(0.3, 0.1, 0.05)));

  const mesh::Footprint sole = mesh::footprint(corners, 0.005);
  CHECK(sole.z_min == Approx(-0.08));
  REQUIRE(sole.polygon.size() == 4);
  CHECK(mesh::distance_outside(sole.polygon, Eigen::Vector2d(0.0, 0.0)) == 0.0);
  CHECK(mesh::distance_outside(sole.polygon, Eigen::Vector2d(0.2, 0.05)) == 0.0);
  CHECK(mesh::distance_outside(sole.polygon, Eigen::Vector2d(0.25, 0.0)) == Approx(0.05));
  CHECK(mesh::distance_outside(sole.polygon, Eigen::Vector2d(0.23, 0.09)) == Approx(0.05));
}
