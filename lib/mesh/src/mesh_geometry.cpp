#include "dcmstress/mesh/mesh_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

namespace dcmstress::mesh {
namespace {

// z of the cross product of (a - o) and (b - o).
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double distance_to_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (a + t * d - p).norm();
}

/// Andrew's monotone chain: counter-clockwise, without collinear points.
std::vector<Eigen::Vector2d> hull_2d(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const Eigen::Vector2d& p : points) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

std::vector<Eigen::Vector3d> scaled(const std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& scale) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(vertices.size());
  for (const Eigen::Vector3d& p : vertices) out.push_back(p.cwiseProduct(scale));
  return out;
}

double thickness(const std::vector<Eigen::Vector3d>& vertices) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : vertices) mean += p;
  mean /= static_cast<double>(vertices.size());
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : vertices) spread += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(spread);
  const Eigen::Vector3d least = eig.eigenvectors().col(0);  // eigenvalues ascending
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (const Eigen::Vector3d& p : vertices) {
    lo = std::min(lo, least.dot(p));
    hi = std::max(hi, least.dot(p));
  }
  return hi - lo;
}

BoundingBox bounding_box(const std::vector<Eigen::Vector3d>& vertices) {
  Eigen::Vector3d lo = vertices.front();
  Eigen::Vector3d hi = vertices.front();
  for (const Eigen::Vector3d& p : vertices) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return BoundingBox{0.5 * (lo + hi), hi - lo};
}

Footprint footprint(const std::vector<Eigen::Vector3d>& vertices, double tolerance) {
  Footprint out;
  out.z_min = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : vertices) out.z_min = std::min(out.z_min, p.z());
  std::vector<Eigen::Vector2d> low;
  for (const Eigen::Vector3d& p : vertices) {
    if (p.z() <= out.z_min + tolerance) low.push_back(p.head<2>());
  }
  out.polygon = hull_2d(std::move(low));
  return out;
}

double distance_outside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  if (n == 1) return (polygon.front() - p).norm();
  bool inside = n >= 3;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    inside = inside && cross(a, b, p) >= 0.0;
    nearest = std::min(nearest, distance_to_segment(a, b, p));
  }
  return inside ? 0.0 : nearest;
}

}  // namespace dcmstress::mesh
