#pragma once
/// @file
/// Geometry of a mesh's vertex set, shared by the robot folder's checks and
/// the engines: the URDF's scale, whether the convex hull has a volume, the
/// bounding box, and the footprint of the lowest vertices (a sole).

#include <vector>

#include <Eigen/Core>

namespace dcmstress::mesh {

/// m, the least thickness of a mesh's convex hull (its extent along the
/// direction of least spread) for it to count as a volume.
inline constexpr double kMinThickness = 1e-4;

/// Each vertex multiplied componentwise by `scale` (URDF <mesh scale>).
std::vector<Eigen::Vector3d> scaled(const std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& scale);

/// m, the extent of the vertices along the principal direction of their least
/// spread: 0 when they are coplanar, collinear or one point (the convex hull
/// then has no volume). Needs at least one vertex.
double thickness(const std::vector<Eigen::Vector3d>& vertices);

/// An axis-aligned box in the frame of the vertices.
struct BoundingBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< m
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    ///< m, edge lengths
};

/// The smallest box, aligned with the vertices' frame, that holds them. Needs
/// at least one vertex.
BoundingBox bounding_box(const std::vector<Eigen::Vector3d>& vertices);

/// The sole of a convex mesh resting on a plane z = const of the vertices'
/// frame: the 2D convex hull (x, y; counter-clockwise, without collinear
/// points) of the vertices within `tolerance` m of the lowest z, and that z.
struct Footprint {
  double z_min = 0.0;                    ///< m
  std::vector<Eigen::Vector2d> polygon;  ///< m
};
Footprint footprint(const std::vector<Eigen::Vector3d>& vertices, double tolerance);

/// m, the distance from p to a convex polygon (counter-clockwise); 0 inside or
/// on it. The polygon must not be empty.
double distance_outside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace dcmstress::mesh
