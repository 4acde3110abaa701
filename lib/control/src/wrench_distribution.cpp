#include "dcmstress/control/wrench_distribution.hpp"

#include <algorithm>
#include <cassert>

#include <Eigen/Geometry>

namespace dcmstress::control {
namespace {

dcm::ConvexPolygon world_polygon(const SupportFoot& foot) {
  return foot.polygon->rotated(foot.yaw).translated(foot.p_W_sole.head<2>());
}

/// Points of the convex hull of both polygons' vertices, allocation-free.
struct VertexSet {
  std::array<Eigen::Vector2d, 2 * dcm::kMaxPolygonVertices> points;
  std::size_t size = 0;
  void add(const dcm::ConvexPolygon& p) {
    for (std::size_t j = 0; j < p.size(); ++j) points[size++] = p.vertex(j);
  }
};

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool in_triangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 const Eigen::Vector2d& c) {
  const double d1 = cross(b - a, p - a), d2 = cross(c - b, p - b), d3 = cross(a - c, p - c);
  return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

Eigen::Vector2d closest_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

/// The closest point of the convex hull of the vertex set to p. A point
/// inside the hull lies in a triangle of vertices (Caratheodory); the closest
/// point of an outside point lies on a hull edge, and every segment between
/// two vertices lies in the hull, so the nearest of all such segments is it.
Eigen::Vector2d closest_in_hull(const VertexSet& set, const Eigen::Vector2d& p) {
  const auto& v = set.points;
  const std::size_t n = set.size;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      for (std::size_t k = j + 1; k < n; ++k)
        if (in_triangle(p, v[i], v[j], v[k])) return p;
  Eigen::Vector2d best = v[0];
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i; j < n; ++j) {
      const Eigen::Vector2d c = closest_on_segment(p, v[i], v[j]);
      if ((c - p).squaredNorm() < (best - p).squaredNorm()) best = c;
    }
  return best;
}

/// Load shares of two feet from where c lies between their centres, capped by
/// the share limits and normalised to sum 1.
std::array<double, 2> shares(const std::array<SupportFoot, 2>& feet, const Eigen::Vector2d& c) {
  const Eigen::Vector2d o0 = feet[0].p_W_sole.head<2>(), o1 = feet[1].p_W_sole.head<2>();
  const Eigen::Vector2d seg = o1 - o0;
  const double len2 = seg.squaredNorm();
  const double s = len2 > 1e-12 ? std::clamp((c - o0).dot(seg) / len2, 0.0, 1.0) : 0.5;
  std::array<double, 2> w{1.0 - s, s};
  for (int i = 0; i < 2; ++i) w[i] = std::min(w[i], feet[i].share_limit);
  for (int i = 0; i < 2; ++i) {
    const int j = 1 - i;
    if (w[i] + w[j] < 1.0) w[j] = std::min(1.0 - w[i], feet[j].share_limit);
  }
  const double sum = w[0] + w[1];
  return {w[0] / sum, w[1] / sum};
}

}  // namespace

WrenchDistribution distribute_wrench(const WrenchDistributionConfig& config, const Eigen::Vector3d& F_W,
                                     const Eigen::Vector3d& M_W_com, const Eigen::Vector3d& p_W_com,
                                     const std::array<SupportFoot, 2>& feet) {
  WrenchDistribution out;
  const bool active[2] = {feet[0].share_limit > 0.0, feet[1].share_limit > 0.0};
  assert(active[0] || active[1]);
  if (F_W.z() < config.min_normal_force) return out;

  const dcm::ConvexPolygon poly0 = active[0] ? world_polygon(feet[0]) : dcm::ConvexPolygon();
  const dcm::ConvexPolygon poly1 = active[1] ? world_polygon(feet[1]) : dcm::ConvexPolygon();
  VertexSet support;
  if (active[0]) support.add(poly0);
  if (active[1]) support.add(poly1);
  const double h = active[0] && active[1] ? 0.5 * (feet[0].p_W_sole.z() + feet[1].p_W_sole.z())
                                          : (active[0] ? feet[0].p_W_sole.z() : feet[1].p_W_sole.z());

  Eigen::Vector3d F = F_W;
  const Eigen::Vector2d x = p_W_com.head<2>();
  const double d_z = h - p_W_com.z();

  // 1. The force line through the CoM must meet the ground inside the support.
  Eigen::Vector2d cmp = x + d_z * F.head<2>() / F.z();
  const Eigen::Vector2d cmp_in = closest_in_hull(support, cmp);
  if ((cmp_in - cmp).norm() > 1e-12) {
    out.cmp_saturated = true;
    cmp = cmp_in;
    F.head<2>() = F.z() * (cmp - x) / d_z;
  }
  // 3. Friction cone of the total force (cmp moves toward the CoM projection).
  const double f_xy = F.head<2>().norm(), f_max = config.friction * F.z();
  if (f_xy > f_max) {
    F.head<2>() *= f_max / f_xy;
    cmp = x + d_z * F.head<2>() / F.z();
  }
  // 2. The torso moment moves the centre of pressure within the support.
  Eigen::Vector2d c = cmp;
  if (!out.cmp_saturated) c = closest_in_hull(support, cmp + Eigen::Vector2d(-M_W_com.y(), M_W_com.x()) / F.z());

  const Eigen::Vector2d d = c - x;
  const double tau_z_max = config.friction * F.z() * config.torsion_radius;
  const double tau_z = std::clamp(M_W_com.z() - (d.x() * F.y() - d.y() * F.x()), -tau_z_max, tau_z_max);

  std::array<double, 2> w{active[0] ? 1.0 : 0.0, active[1] ? 1.0 : 0.0};
  if (active[0] && active[1]) w = shares(feet, c);
  const Eigen::Vector2d centre = w[0] * feet[0].p_W_sole.head<2>() + w[1] * feet[1].p_W_sole.head<2>();
  const Eigen::Vector2d offset = c - centre;

  for (int i = 0; i < 2; ++i) {
    FootWrench& fw = out.feet[i];
    fw.share = w[i];
    if (w[i] <= 0.0) continue;
    const dcm::ConvexPolygon& poly = i == 0 ? poly0 : poly1;
    fw.cop_W = poly.closest_point(feet[i].p_W_sole.head<2>() + offset);
    fw.f_W = w[i] * F;
    const Eigen::Vector3d r(fw.cop_W.x() - feet[i].p_W_sole.x(), fw.cop_W.y() - feet[i].p_W_sole.y(), 0.0);
    fw.tau_W_sole = r.cross(fw.f_W) + Eigen::Vector3d(0.0, 0.0, w[i] * tau_z);
  }
  out.f_W_total = F;
  out.cop_W = w[0] * out.feet[0].cop_W + w[1] * out.feet[1].cop_W;
  return out;
}

}  // namespace dcmstress::control
