#pragma once
/// @file
/// Convex polygons in the xy-plane with both representations: vertices
/// (V-representation, counter-clockwise) and half-planes n^T x <= offset
/// (H-representation, one per edge). Fixed capacity, so that scaling,
/// rotation, Minkowski sums and the closest-point projection of the control
/// tick never allocate.

#include <array>
#include <cstddef>
#include <span>

#include <Eigen/Core>

namespace dcmstress::dcm {

/// Largest vertex count of a ConvexPolygon.
inline constexpr std::size_t kMaxPolygonVertices = 16;

/// The half-plane normal^T x <= offset, with a unit outward normal.
struct HalfPlane {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  double offset = 0.0;  ///< m
};

/// A convex polygon; degenerate ones (a point, a segment) are allowed, as
/// they arise when a set is scaled to zero. Vertices are counter-clockwise,
/// pairwise distinct and without collinear triples.
class ConvexPolygon {
 public:
  /// The single point at the origin.
  ConvexPolygon() noexcept;

  /// The rectangle [-half_length, half_length] x [-half_width, half_width], m.
  /// @throws std::invalid_argument unless both half sizes are finite and > 0.
  static ConvexPolygon rectangle(double half_length, double half_width);
  /// The convex hull of the points, given in any order.
  /// @throws std::invalid_argument if there are no points, a point is not
  /// finite, or the hull has more than kMaxPolygonVertices vertices.
  static ConvexPolygon from_vertices(std::span<const Eigen::Vector2d> points);
  /// The intersection of the half-planes (normals need not be unit).
  /// @throws std::invalid_argument if it is empty, unbounded, or has more
  /// than kMaxPolygonVertices vertices.
  static ConvexPolygon from_half_planes(std::span<const HalfPlane> half_planes);

  std::size_t size() const noexcept { return n_; }
  const Eigen::Vector2d& vertex(std::size_t j) const noexcept { return v_[j]; }
  /// Half-plane of the edge from vertex j to vertex j+1 (size() >= 3).
  HalfPlane half_plane(std::size_t j) const noexcept;

  /// True if p lies in the polygon (boundary included); false for every p
  /// when the polygon is a point or a segment, unless p is one of its points.
  bool contains(const Eigen::Vector2d& p) const noexcept;
  /// The exact closest point of the polygon to p (p itself if inside).
  Eigen::Vector2d closest_point(const Eigen::Vector2d& p) const noexcept;

  /// {s x | x in P} for s >= 0; collapses to the origin for s below 1e-12.
  ConvexPolygon scaled(double s) const noexcept;
  /// {R(yaw) x | x in P}.
  ConvexPolygon rotated(double yaw) const noexcept;
  /// {x + d | x in P}.
  ConvexPolygon translated(const Eigen::Vector2d& d) const noexcept;

  /// Builds from at most kMaxPolygonVertices points already in convex
  /// position, counter-clockwise; drops duplicates and collinear points.
  static ConvexPolygon from_ccw_vertices(std::span<const Eigen::Vector2d> ccw) noexcept;

 private:
  std::array<Eigen::Vector2d, kMaxPolygonVertices> v_;
  std::size_t n_ = 0;
};

/// Minkowski sum {a + b | a in A, b in B}, by merging the edges by angle, O(|A| + |B|).
/// Requires A.size() + B.size() <= kMaxPolygonVertices.
ConvexPolygon minkowski_sum(const ConvexPolygon& a, const ConvexPolygon& b) noexcept;

}  // namespace dcmstress::dcm
