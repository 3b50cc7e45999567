#pragma once
// Delaunay triangulation of a small planar point set (formation sample ball positions) and
// piecewise-linear interpolation over it, as librcsc's DelaunayTriangulation formation does:
// barycentric weights inside a triangle, projection onto the nearest hull edge outside.

#include <array>
#include <span>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/geom/vec2.hpp"

namespace unison {

/// Indices of a triangle's vertices into DelaunayTriangulation::points(), ordered so that
/// cross(b - a, c - a) > 0.
struct Triangle {
  std::array<int, 3> v{};
};

/// Where a query point falls: up to three vertices and their interpolation weights (>= 0,
/// summing to 1). Inside the hull all three are used; outside, the point is projected onto the
/// nearest hull edge and only v[0], v[1] carry weight (w[2] == 0).
struct Barycentric {
  std::array<int, 3> v{};
  std::array<double, 3> w{};
  bool inside = false;  ///< true when the query lies in (or on) a triangle
};

class DelaunayTriangulation {
 public:
  /// Bowyer–Watson insertion with a tolerance-aware in-circle test (cocircular points, e.g. a
  /// rectangular sample grid, are legal). Fails for < 3 points, duplicate points (closer than
  /// 1e-9 m) or when all points are collinear. The result is verified: the triangles must tile
  /// the convex hull exactly (area check), otherwise an error is returned.
  static Expected<DelaunayTriangulation> build(std::span<const Vec2> points);

  [[nodiscard]] const std::vector<Vec2>& points() const { return points_; }
  [[nodiscard]] const std::vector<Triangle>& triangles() const { return triangles_; }
  /// Edges that belong to exactly one triangle (the convex hull boundary), as vertex index pairs.
  [[nodiscard]] const std::vector<std::array<int, 2>>& hull_edges() const { return hull_edges_; }

  /// Interpolation weights for p (see Barycentric). Continuous in p.
  [[nodiscard]] Barycentric locate(const Vec2& p) const;

 private:
  std::vector<Vec2> points_;
  std::vector<Triangle> triangles_;
  std::vector<std::array<int, 2>> hull_edges_;
};

}  // namespace unison
