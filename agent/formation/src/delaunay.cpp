#include "unison/formation/delaunay.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace unison {
namespace {

double orient(const Vec2& a, const Vec2& b, const Vec2& c) { return (b - a).cross(c - a); }

/// True when d lies strictly inside the circumcircle of the counter-clockwise (orient > 0)
/// triangle abc. Determinants within a relative tolerance of zero count as "on the circle" and
/// therefore "not inside": for cocircular points either diagonal is a valid Delaunay edge, and
/// treating the near-zero case consistently as outside keeps every cavity star-shaped.
bool in_circumcircle(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double adx = a.x - d.x, ady = a.y - d.y;
  const double bdx = b.x - d.x, bdy = b.y - d.y;
  const double cdx = c.x - d.x, cdy = c.y - d.y;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double t1 = alift * (bdx * cdy - cdx * bdy);
  const double t2 = blift * (cdx * ady - adx * cdy);
  const double t3 = clift * (adx * bdy - bdx * ady);
  const double det = t1 + t2 + t3;
  const double permanent = alift * (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) +
                           blift * (std::fabs(cdx * ady) + std::fabs(adx * cdy)) +
                           clift * (std::fabs(adx * bdy) + std::fabs(bdx * ady));
  return det > 1e-10 * permanent;
}

/// Convex hull area (Andrew's monotone chain), for verifying the triangulation.
double hull_area(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && orient(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && orient(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  h.resize(k > 0 ? k - 1 : 0);
  double area = 0.0;
  for (std::size_t i = 0; i < h.size(); ++i) area += h[i].cross(h[(i + 1) % h.size()]);
  return 0.5 * area;
}

}  // namespace

Expected<DelaunayTriangulation> DelaunayTriangulation::build(std::span<const Vec2> points) {
  const int n = static_cast<int>(points.size());
  if (n < 3) return unexpected(fmt::format("need at least 3 points to triangulate, got {}", n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < i; ++j)
      if (points[i].dist(points[j]) < 1e-9)
        return unexpected(
            fmt::format("points {} and {} coincide at ({}, {})", j, i, points[i].x, points[i].y));

  // Bowyer–Watson with a single ghost vertex at infinity (index kGhost) instead of a finite
  // super triangle: a finite super triangle loses thin hull triangles (e.g. along a touch line
  // full of collinear samples). Each hull edge a->b (interior on its left) has a ghost triangle
  // (b, a, ghost) whose "circumcircle" is the open half-plane outside the edge plus the open
  // edge itself (Shewchuk's rule).
  constexpr int kGhost = -1;
  const auto pts = points;
  const auto orient_tol = [&](int a, int b, const Vec2& p) {
    const double o = orient(pts[a], pts[b], p);
    const double scale = pts[a].dist(pts[b]) * (pts[a].dist(p) + pts[b].dist(p));
    return std::fabs(o) <= 1e-12 * scale ? 0.0 : o;
  };
  const auto in_cavity = [&](const Triangle& t, const Vec2& p) {
    int g = -1;
    for (int k = 0; k < 3; ++k)
      if (t.v[k] == kGhost) g = k;
    if (g < 0) return in_circumcircle(pts[t.v[0]], pts[t.v[1]], pts[t.v[2]], p);
    const int x = t.v[(g + 1) % 3], y = t.v[(g + 2) % 3];  // ghost triangle (x, y, ghost)
    const double o = orient_tol(x, y, p);
    if (o > 0) return true;
    if (o < 0) return false;
    const Vec2 d = pts[y] - pts[x];
    const double s = (p - pts[x]).dot(d);
    return s > 0 && s < d.length2();
  };

  // Seed: the first non-degenerate triangle.
  int i2 = -1;
  for (int i = 2; i < n && i2 < 0; ++i)
    if (orient_tol(0, 1, pts[i]) != 0.0) i2 = i;
  if (i2 < 0) return unexpected("all points are collinear: nothing to triangulate");
  std::vector<Triangle> tris;
  {
    int a = 0, b = 1, c = i2;
    if (orient(pts[a], pts[b], pts[c]) < 0) std::swap(b, c);
    tris = {{{a, b, c}}, {{b, a, kGhost}}, {{c, b, kGhost}}, {{a, c, kGhost}}};
  }

  std::map<std::pair<int, int>, int> edge_count;
  std::vector<char> bad;
  for (int i = 2; i < n; ++i) {
    if (i == i2) continue;
    const Vec2& p = pts[i];
    edge_count.clear();
    bad.assign(tris.size(), 0);
    bool any_bad = false;
    for (std::size_t k = 0; k < tris.size(); ++k) {
      if (!in_cavity(tris[k], p)) continue;
      bad[k] = 1;
      any_bad = true;
      for (int e = 0; e < 3; ++e) {
        const int a = tris[k].v[e], b = tris[k].v[(e + 1) % 3];
        ++edge_count[{std::min(a, b), std::max(a, b)}];
      }
    }
    if (!any_bad)
      return unexpected(
          fmt::format("point {} ({}, {}) lies in no circumcircle (numerical failure)", i, p.x, p.y));
    std::vector<Triangle> next;
    next.reserve(tris.size() + 4);
    for (std::size_t k = 0; k < tris.size(); ++k) {
      if (!bad[k]) {
        next.push_back(tris[k]);
        continue;
      }
      for (int e = 0; e < 3; ++e) {
        const int a = tris[k].v[e], b = tris[k].v[(e + 1) % 3];
        if (edge_count[{std::min(a, b), std::max(a, b)}] != 1) continue;
        // Boundary edge a->b of the cavity (cavity on its left): the new triangle (a, b, p).
        if (a != kGhost && b != kGhost && orient(pts[a], pts[b], p) <= 0)
          return unexpected(
              fmt::format("point {} ({}, {}) makes a degenerate triangle (numerical failure)", i, p.x, p.y));
        next.push_back({{a, b, i}});
      }
    }
    tris = std::move(next);
  }

  DelaunayTriangulation dt;
  dt.points_.assign(points.begin(), points.end());
  for (const Triangle& t : tris) {
    int g = -1;
    for (int k = 0; k < 3; ++k)
      if (t.v[k] == kGhost) g = k;
    if (g < 0) {
      dt.triangles_.push_back(t);
    } else {
      const int x = t.v[(g + 1) % 3], y = t.v[(g + 2) % 3];
      dt.hull_edges_.push_back({std::min(x, y), std::max(x, y)});
    }
  }
  std::sort(dt.hull_edges_.begin(), dt.hull_edges_.end());

  // Verify that the triangles tile the convex hull exactly.
  double area = 0.0;
  for (const Triangle& t : dt.triangles_) area += 0.5 * orient(pts[t.v[0]], pts[t.v[1]], pts[t.v[2]]);
  const double hull = hull_area(dt.points_);
  if (std::fabs(area - hull) > 1e-9 * std::max(1.0, hull))
    return unexpected(fmt::format(
        "triangulation covers area {} but the convex hull has {} (numerical failure)", area, hull));
  return dt;
}

Barycentric DelaunayTriangulation::locate(const Vec2& p) const {
  // Linear scan: formations have tens of samples, so a walk or grid index would not pay off.
  for (const Triangle& t : triangles_) {
    const Vec2& a = points_[t.v[0]];
    const Vec2& b = points_[t.v[1]];
    const Vec2& c = points_[t.v[2]];
    const double area = orient(a, b, c);
    const double wa = orient(p, b, c) / area;
    const double wb = orient(a, p, c) / area;
    const double wc = 1.0 - wa - wb;
    constexpr double kTol = -1e-12;
    if (wa >= kTol && wb >= kTol && wc >= kTol) {
      Barycentric r{t.v, {std::max(wa, 0.0), std::max(wb, 0.0), std::max(wc, 0.0)}, true};
      const double s = r.w[0] + r.w[1] + r.w[2];
      for (double& w : r.w) w /= s;
      return r;
    }
  }
  // Outside the hull: nearest point on the hull boundary, linear along that edge.
  Barycentric best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (const auto& e : hull_edges_) {
    const Vec2& a = points_[e[0]];
    const Vec2& b = points_[e[1]];
    const Vec2 d = b - a;
    const double t = std::clamp((p - a).dot(d) / d.length2(), 0.0, 1.0);
    const double d2 = (a + d * t).dist2(p);
    if (d2 < best_d2) {
      best_d2 = d2;
      best = Barycentric{{e[0], e[1], e[0]}, {1.0 - t, t, 0.0}, false};
    }
  }
  return best;
}

}  // namespace unison
