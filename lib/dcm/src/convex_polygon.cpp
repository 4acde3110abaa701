#include "dcmstress/dcm/convex_polygon.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "dcmstress/dcm/footstep_plan.hpp"

namespace dcmstress::dcm {

namespace {

/// Vertices closer than this are one vertex, m.
constexpr double kDistanceTolerance = 1e-12;
/// Consecutive edges whose angle has a sine below this are collinear.
constexpr double kSineTolerance = 1e-12;
/// Scale factors below this collapse a polygon to a point.
constexpr double kScaleTolerance = 1e-12;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) noexcept { return a.x() * b.y() - a.y() * b.x(); }

/// Andrew's monotone chain; returns the strictly convex hull, counter-clockwise.
std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> points) {
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (points.size() < 3) {
    return points;
  }
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {
    while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0) {
      --k;
    }
    hull[k++] = p;
  }
  const std::size_t lower = k + 1;
  for (std::size_t i = points.size() - 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 1] - hull[k - 2], points[i] - hull[k - 2]) <= 0.0) {
      --k;
    }
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

ConvexPolygon from_hull(const std::vector<Eigen::Vector2d>& hull, const char* where) {
  if (hull.size() > kMaxPolygonVertices) {
    throw std::invalid_argument(std::string(where) + ": the polygon has " + std::to_string(hull.size()) +
                                " vertices; at most " + std::to_string(kMaxPolygonVertices) + " are allowed");
  }
  return ConvexPolygon::from_ccw_vertices(hull);
}

/// Index of the lowest vertex (smallest y, then smallest x).
std::size_t lowest_vertex(const ConvexPolygon& p) noexcept {
  std::size_t best = 0;
  for (std::size_t j = 1; j < p.size(); ++j) {
    const auto& v = p.vertex(j);
    const auto& b = p.vertex(best);
    if (v.y() < b.y() || (v.y() == b.y() && v.x() < b.x())) {
      best = j;
    }
  }
  return best;
}

}  // namespace

ConvexPolygon::ConvexPolygon() noexcept : n_(1) { v_[0].setZero(); }

ConvexPolygon ConvexPolygon::rectangle(double half_length, double half_width) {
  if (!std::isfinite(half_length) || !std::isfinite(half_width) || half_length <= 0.0 || half_width <= 0.0) {
    throw std::invalid_argument("ConvexPolygon::rectangle: half sizes must be finite and > 0, got " +
                                std::to_string(half_length) + " x " + std::to_string(half_width));
  }
  const std::array<Eigen::Vector2d, 4> ccw{Eigen::Vector2d(-half_length, -half_width),
                                           Eigen::Vector2d(half_length, -half_width),
                                           Eigen::Vector2d(half_length, half_width),
                                           Eigen::Vector2d(-half_length, half_width)};
  return from_ccw_vertices(ccw);
}

ConvexPolygon ConvexPolygon::from_vertices(std::span<const Eigen::Vector2d> points) {
  if (points.empty()) {
    throw std::invalid_argument("ConvexPolygon::from_vertices: no points given");
  }
  for (const auto& p : points) {
    if (!p.allFinite()) {
      throw std::invalid_argument("ConvexPolygon::from_vertices: a point is not finite");
    }
  }
  return from_hull(convex_hull({points.begin(), points.end()}), "ConvexPolygon::from_vertices");
}

ConvexPolygon ConvexPolygon::from_half_planes(std::span<const HalfPlane> half_planes) {
  const char* where = "ConvexPolygon::from_half_planes";
  std::vector<HalfPlane> unit;
  std::vector<double> angles;
  for (const auto& h : half_planes) {
    const double norm = h.normal.norm();
    if (!std::isfinite(norm) || norm == 0.0 || !std::isfinite(h.offset)) {
      throw std::invalid_argument(std::string(where) + ": a normal is zero or a value is not finite");
    }
    unit.push_back({h.normal / norm, h.offset / norm});
    angles.push_back(std::atan2(h.normal.y(), h.normal.x()));
  }
  std::sort(angles.begin(), angles.end());
  bool bounded = !angles.empty();
  for (std::size_t j = 0; bounded && j < angles.size(); ++j) {
    const double next = j + 1 < angles.size() ? angles[j + 1] : angles.front() + 2.0 * std::numbers::pi;
    bounded = next - angles[j] < std::numbers::pi - 1e-12;
  }
  if (!bounded) {
    throw std::invalid_argument(std::string(where) + ": the half-planes do not bound a polygon");
  }
  std::vector<Eigen::Vector2d> corners;
  for (std::size_t i = 0; i < unit.size(); ++i) {
    for (std::size_t j = i + 1; j < unit.size(); ++j) {
      Eigen::Matrix2d A;
      A << unit[i].normal.transpose(), unit[j].normal.transpose();
      if (std::abs(A.determinant()) < 1e-12) {
        continue;
      }
      const Eigen::Vector2d x = A.inverse() * Eigen::Vector2d(unit[i].offset, unit[j].offset);
      const bool feasible = std::all_of(unit.begin(), unit.end(), [&](const HalfPlane& h) {
        return h.normal.dot(x) <= h.offset + 1e-9 * (1.0 + std::abs(h.offset));
      });
      if (feasible) {
        corners.push_back(x);
      }
    }
  }
  if (corners.empty()) {
    throw std::invalid_argument(std::string(where) + ": the half-planes have an empty intersection");
  }
  return from_hull(convex_hull(corners), where);
}

ConvexPolygon ConvexPolygon::from_ccw_vertices(std::span<const Eigen::Vector2d> ccw) noexcept {
  assert(!ccw.empty() && ccw.size() <= kMaxPolygonVertices);
  ConvexPolygon out;
  std::size_t m = 0;
  constexpr double kDistance2 = kDistanceTolerance * kDistanceTolerance;
  constexpr double kSine2 = kSineTolerance * kSineTolerance;
  for (const auto& p : ccw) {
    if (m == 0 || (p - out.v_[m - 1]).squaredNorm() > kDistance2) {
      out.v_[m++] = p;
    }
  }
  while (m > 1 && (out.v_[m - 1] - out.v_[0]).squaredNorm() <= kDistance2) {
    --m;
  }
  bool changed = true;
  while (changed && m >= 3) {
    changed = false;
    for (std::size_t j = 0; j < m; ++j) {
      const Eigen::Vector2d e1 = out.v_[j] - out.v_[(j + m - 1) % m];
      const Eigen::Vector2d e2 = out.v_[(j + 1) % m] - out.v_[j];
      const double c = cross(e1, e2);
      const bool collinear = c * c <= kSine2 * e1.squaredNorm() * e2.squaredNorm();
      const bool straight = collinear && e1.dot(e2) > 0.0;
      const bool reflex = !collinear && c < 0.0;
      if (straight || reflex) {
        std::copy(out.v_.begin() + static_cast<std::ptrdiff_t>(j + 1), out.v_.begin() + static_cast<std::ptrdiff_t>(m),
                  out.v_.begin() + static_cast<std::ptrdiff_t>(j));
        --m;
        changed = true;
        break;
      }
    }
  }
  out.n_ = m;
  return out;
}

HalfPlane ConvexPolygon::half_plane(std::size_t j) const noexcept {
  assert(n_ >= 3 && j < n_);
  const Eigen::Vector2d e = v_[(j + 1) % n_] - v_[j];
  const Eigen::Vector2d normal = Eigen::Vector2d(e.y(), -e.x()).normalized();
  return {normal, normal.dot(v_[j])};
}

bool ConvexPolygon::contains(const Eigen::Vector2d& p) const noexcept {
  if (n_ < 3) {
    return (closest_point(p) - p).norm() <= kDistanceTolerance;
  }
  for (std::size_t j = 0; j < n_; ++j) {
    if (cross(v_[(j + 1) % n_] - v_[j], p - v_[j]) < 0.0) {
      return false;
    }
  }
  return true;
}

Eigen::Vector2d ConvexPolygon::closest_point(const Eigen::Vector2d& p) const noexcept {
  if (n_ == 1) {
    return v_[0];
  }
  if (n_ >= 3 && contains(p)) {
    return p;
  }
  const std::size_t edges = n_ == 2 ? 1 : n_;
  Eigen::Vector2d best = v_[0];
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < edges; ++j) {
    const Eigen::Vector2d& a = v_[j];
    const Eigen::Vector2d e = v_[(j + 1) % n_] - a;
    const double s = std::clamp((p - a).dot(e) / e.squaredNorm(), 0.0, 1.0);
    const Eigen::Vector2d q = a + s * e;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = q;
    }
  }
  return best;
}

ConvexPolygon ConvexPolygon::scaled(double s) const noexcept {
  assert(s >= -kScaleTolerance);
  if (s < kScaleTolerance) {
    return ConvexPolygon{};
  }
  ConvexPolygon out = *this;
  for (std::size_t j = 0; j < n_; ++j) {
    out.v_[j] *= s;
  }
  return out;
}

ConvexPolygon ConvexPolygon::rotated(double yaw) const noexcept {
  const Eigen::Matrix2d R = yaw_rotation(yaw);
  ConvexPolygon out = *this;
  for (std::size_t j = 0; j < n_; ++j) {
    out.v_[j] = R * v_[j];
  }
  return out;
}

ConvexPolygon ConvexPolygon::translated(const Eigen::Vector2d& d) const noexcept {
  ConvexPolygon out = *this;
  for (std::size_t j = 0; j < n_; ++j) {
    out.v_[j] += d;
  }
  return out;
}

ConvexPolygon minkowski_sum(const ConvexPolygon& a, const ConvexPolygon& b) noexcept {
  assert(a.size() + b.size() <= kMaxPolygonVertices);
  const std::size_t n = a.size();
  const std::size_t m = b.size();
  const std::size_t a0 = lowest_vertex(a);
  const std::size_t b0 = lowest_vertex(b);
  const auto va = [&](std::size_t i) -> const Eigen::Vector2d& { return a.vertex((a0 + i) % n); };
  const auto vb = [&](std::size_t j) -> const Eigen::Vector2d& { return b.vertex((b0 + j) % m); };
  std::array<Eigen::Vector2d, kMaxPolygonVertices> sum;
  std::size_t k = 0;
  std::size_t i = 0;
  std::size_t j = 0;
  while ((i < n || j < m) && k < kMaxPolygonVertices) {
    sum[k++] = va(i) + vb(j);
    const double c = cross(va(i + 1) - va(i), vb(j + 1) - vb(j));
    const bool advance_a = c >= 0.0 && i < n;
    const bool advance_b = c <= 0.0 && j < m;
    i += advance_a ? 1 : 0;
    j += advance_b ? 1 : 0;
    if (!advance_a && !advance_b) {
      i += i < n ? 1 : 0;
      j += j < m ? 1 : 0;
    }
  }
  return ConvexPolygon::from_ccw_vertices(std::span<const Eigen::Vector2d>(sum.data(), k));
}

}  // namespace dcmstress::dcm
