#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "dcmstress/dcm/convex_polygon.hpp"

using namespace dcmstress::dcm;

namespace {

ConvexPolygon hexagon() {
  const std::vector<Eigen::Vector2d> pts{{0.3, 0.0},   {0.15, 0.2},  {-0.1, 0.22}, {-0.25, 0.0},
                                         {-0.1, -0.2}, {0.2, -0.15}, {0.0, 0.0},   {0.05, 0.1}};
  return ConvexPolygon::from_vertices(pts);
}

/// Uniform random points of the polygon, by rejection from its bounding box.
std::vector<Eigen::Vector2d> sample_inside(const ConvexPolygon& p, std::size_t count, std::mt19937& rng) {
  Eigen::Vector2d lo = p.vertex(0);
  Eigen::Vector2d hi = p.vertex(0);
  for (std::size_t j = 1; j < p.size(); ++j) {
    lo = lo.cwiseMin(p.vertex(j));
    hi = hi.cwiseMax(p.vertex(j));
  }
  std::uniform_real_distribution<double> ux(lo.x(), hi.x());
  std::uniform_real_distribution<double> uy(lo.y(), hi.y());
  std::vector<Eigen::Vector2d> out;
  while (out.size() < count) {
    const Eigen::Vector2d q(ux(rng), uy(rng));
    bool inside = true;
    for (std::size_t j = 0; j < p.size(); ++j) {
      const HalfPlane h = p.half_plane(j);
      inside = inside && h.normal.dot(q) <= h.offset;
    }
    if (inside) {
      out.push_back(q);
    }
  }
  return out;
}

}  // namespace

TEST_CASE("from_vertices keeps the convex hull, counter-clockwise") {
  const ConvexPolygon p = hexagon();
  REQUIRE(p.size() == 6);
  for (std::size_t j = 0; j < p.size(); ++j) {
    const Eigen::Vector2d e1 = p.vertex((j + 1) % 6) - p.vertex(j);
    const Eigen::Vector2d e2 = p.vertex((j + 2) % 6) - p.vertex((j + 1) % 6);
    CHECK(e1.x() * e2.y() - e1.y() * e2.x() > 0.0);
  }
  CHECK_THROWS_AS(ConvexPolygon::from_vertices({}), std::invalid_argument);
  CHECK_THROWS_AS(ConvexPolygon::rectangle(0.0, 0.1), std::invalid_argument);
}

TEST_CASE("H- and V-representations describe the same polygon") {
  const ConvexPolygon p = hexagon();
  std::vector<HalfPlane> h;
  for (std::size_t j = 0; j < p.size(); ++j) {
    HalfPlane hp = p.half_plane(j);
    hp.normal *= 3.0;  // non-unit normals are allowed
    hp.offset *= 3.0;
    h.push_back(hp);
  }
  h.push_back({Eigen::Vector2d(1.0, 0.0), 5.0});  // redundant
  const ConvexPolygon q = ConvexPolygon::from_half_planes(h);
  REQUIRE(q.size() == p.size());
  for (std::size_t j = 0; j < p.size(); ++j) {
    double nearest = 1.0;
    for (std::size_t k = 0; k < q.size(); ++k) {
      nearest = std::min(nearest, (p.vertex(j) - q.vertex(k)).norm());
    }
    CHECK(nearest < 1e-12);
  }
  const std::vector<HalfPlane> open{{Eigen::Vector2d(1, 0), 1.0}, {Eigen::Vector2d(0, 1), 1.0}};
  CHECK_THROWS_AS(ConvexPolygon::from_half_planes(open), std::invalid_argument);
  const std::vector<HalfPlane> empty{{Eigen::Vector2d(1, 0), -1.0},
                                     {Eigen::Vector2d(-1, 0), -1.0},
                                     {Eigen::Vector2d(0, 1), 1.0},
                                     {Eigen::Vector2d(0, -1), 1.0}};
  CHECK_THROWS_AS(ConvexPolygon::from_half_planes(empty), std::invalid_argument);
}

TEST_CASE("projection: inside unchanged, idempotent, never farther than any sampled point of the set") {
  std::mt19937 rng(7);
  const ConvexPolygon p = hexagon().rotated(0.3).translated(Eigen::Vector2d(0.1, -0.05));
  const auto samples = sample_inside(p, 10000, rng);
  for (std::size_t s = 0; s < 200; ++s) {
    CHECK(p.closest_point(samples[s]) == samples[s]);
  }
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector2d q(u(rng), u(rng));
    const Eigen::Vector2d c = p.closest_point(q);
    CHECK((p.closest_point(c) - c).norm() < 1e-15);
    const double d = (q - c).norm();
    double nearest_sample = 1e9;
    for (const auto& s : samples) {
      nearest_sample = std::min(nearest_sample, (q - s).norm());
    }
    CHECK(d <= nearest_sample + 1e-15);
  }
}

TEST_CASE("projection is exact on edges, at vertices, and for points off a vertex") {
  const ConvexPolygon r = ConvexPolygon::rectangle(0.05, 0.03);
  CHECK(r.closest_point(Eigen::Vector2d(0.05, 0.01)) == Eigen::Vector2d(0.05, 0.01));
  CHECK(r.closest_point(Eigen::Vector2d(0.05, 0.03)) == Eigen::Vector2d(0.05, 0.03));
  CHECK(r.closest_point(Eigen::Vector2d(0.2, 0.2)).isApprox(Eigen::Vector2d(0.05, 0.03)));
  CHECK(r.closest_point(Eigen::Vector2d(0.01, -0.4)).isApprox(Eigen::Vector2d(0.01, -0.03)));
  CHECK(r.contains(Eigen::Vector2d(-0.05, 0.0)));
  CHECK_FALSE(r.contains(Eigen::Vector2d(-0.0500001, 0.0)));

  const ConvexPolygon point = r.scaled(0.0);
  CHECK(point.size() == 1);
  CHECK(point.closest_point(Eigen::Vector2d(1.0, 2.0)) == Eigen::Vector2d::Zero());
}

TEST_CASE("the Minkowski sum equals the hull of all pairwise vertex sums") {
  const ConvexPolygon a = ConvexPolygon::rectangle(0.05, 0.03).rotated(0.4).translated(Eigen::Vector2d(0.1, 0.2));
  const ConvexPolygon b = ConvexPolygon::rectangle(0.02, 0.04).rotated(-0.2);
  std::vector<Eigen::Vector2d> sums;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      sums.push_back(a.vertex(i) + b.vertex(j));
    }
  }
  const ConvexPolygon hull = ConvexPolygon::from_vertices(sums);
  const ConvexPolygon sum = minkowski_sum(a, b);
  REQUIRE(sum.size() == hull.size());
  REQUIRE(sum.size() == 8);
  for (std::size_t j = 0; j < sum.size(); ++j) {
    double nearest = 1.0;
    for (std::size_t k = 0; k < hull.size(); ++k) {
      nearest = std::min(nearest, (sum.vertex(j) - hull.vertex(k)).norm());
    }
    CHECK(nearest < 1e-15);
  }
  // Parallel edges merge; a point only translates.
  CHECK(minkowski_sum(a, a.scaled(0.5)).size() == 4);
  const ConvexPolygon shifted = minkowski_sum(b, ConvexPolygon{}.translated(Eigen::Vector2d(1.0, 0.0)));
  REQUIRE(shifted.size() == 4);
  CHECK(shifted.contains(Eigen::Vector2d(1.0, 0.0)));
  CHECK_FALSE(shifted.contains(Eigen::Vector2d(0.0, 0.0)));
}
