#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "unison/formation/delaunay.hpp"

namespace unison {
namespace {

/// Empty-circumcircle property, checked with a small tolerance.
bool is_delaunay(const DelaunayTriangulation& dt) {
  const auto& p = dt.points();
  for (const Triangle& t : dt.triangles()) {
    const Vec2 a = p[t.v[0]], b = p[t.v[1]], c = p[t.v[2]];
    const double d = 2 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
    const Vec2 cc{(a.length2() * (b.y - c.y) + b.length2() * (c.y - a.y) + c.length2() * (a.y - b.y)) / d,
                  (a.length2() * (c.x - b.x) + b.length2() * (a.x - c.x) + c.length2() * (b.x - a.x)) / d};
    const double r = cc.dist(a);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (static_cast<int>(i) == t.v[0] || static_cast<int>(i) == t.v[1] || static_cast<int>(i) == t.v[2])
        continue;
      if (cc.dist(p[i]) < r - 1e-7 * (1.0 + r)) return false;
    }
  }
  return true;
}

TEST(Delaunay, RandomPointSetsAreDelaunayAndTileTheHull) {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> ux(-52.5, 52.5), uy(-34, 34);
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Vec2> pts;
    const int n = 3 + trial % 60;
    for (int i = 0; i < n; ++i) pts.push_back({ux(rng), uy(rng)});
    auto dt = DelaunayTriangulation::build(pts);
    ASSERT_TRUE(dt) << dt.error().to_string();
    EXPECT_TRUE(is_delaunay(*dt));
    // Euler: triangles = 2n - 2 - h for points in general position.
    EXPECT_EQ(dt->triangles().size(), 2 * pts.size() - 2 - dt->hull_edges().size());
    ++checked;
  }
  std::printf("checked %d random triangulations\n", checked);
}

TEST(Delaunay, CocircularGridAndCollinearHullPoints) {
  // A rectangular grid: every cell is cocircular and many hull points are collinear, the
  // worst case for Bowyer–Watson and exactly what formation files contain.
  for (int nx : {2, 3, 5, 10}) {
    for (int ny : {2, 3, 5, 7}) {
      std::vector<Vec2> pts;
      for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
          pts.push_back({-52.5 + 105.0 * i / (nx - 1), -34.0 + 68.0 * j / (ny - 1)});
      auto dt = DelaunayTriangulation::build(pts);
      ASSERT_TRUE(dt) << nx << "x" << ny << ": " << dt.error().to_string();
      EXPECT_EQ(dt->triangles().size(), static_cast<std::size_t>(2 * (nx - 1) * (ny - 1)));
      EXPECT_TRUE(is_delaunay(*dt));
    }
  }
}

TEST(Delaunay, RejectsDegenerateInput) {
  const std::vector<Vec2> two{{0, 0}, {1, 1}};
  EXPECT_FALSE(DelaunayTriangulation::build(two));
  const std::vector<Vec2> line{{0, 0}, {1, 1}, {2, 2}, {3, 3}};
  auto r = DelaunayTriangulation::build(line);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("collinear"), std::string::npos);
  const std::vector<Vec2> dup{{0, 0}, {1, 0}, {0, 1}, {1, 0}};
  EXPECT_FALSE(DelaunayTriangulation::build(dup));
}

TEST(Delaunay, LocateWeightsReproduceThePoint) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-30, 30), far(-80, 80);
  std::vector<Vec2> pts;
  for (int i = 0; i < 25; ++i) pts.push_back({u(rng), u(rng)});
  auto dt = DelaunayTriangulation::build(pts);
  ASSERT_TRUE(dt);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 q{far(rng), far(rng)};
    const Barycentric b = dt->locate(q);
    double sum = 0.0;
    Vec2 rec{};
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(b.w[i], 0.0);
      sum += b.w[i];
      rec += dt->points()[b.v[i]] * b.w[i];
    }
    EXPECT_NEAR(sum, 1.0, 1e-12);
    if (b.inside) {
      EXPECT_NEAR(rec.dist(q), 0.0, 1e-9);
    } else {
      // The projection is the closest point of the hull boundary.
      double best = 1e18;
      for (const auto& e : dt->hull_edges()) {
        const Vec2 a = dt->points()[e[0]], c = dt->points()[e[1]];
        const double t = std::clamp((q - a).dot(c - a) / (c - a).length2(), 0.0, 1.0);
        best = std::min(best, (a + (c - a) * t).dist(q));
      }
      EXPECT_NEAR(rec.dist(q), best, 1e-9);
    }
  }
}

}  // namespace
}  // namespace unison
