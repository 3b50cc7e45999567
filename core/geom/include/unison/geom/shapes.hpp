#pragma once
// Pose and simple shapes used by the referee, the sensors and the skills.

#include <algorithm>
#include <optional>

#include "unison/geom/vec2.hpp"

namespace unison {

/// Position [m] and body direction, rcssserver frame.
struct Pose {
  Vec2 pos{};
  Angle body{};
  friend bool operator==(const Pose&, const Pose&) = default;
};

struct Circle {
  Vec2 center{};
  double radius = 0.0;
  [[nodiscard]] bool contains(const Vec2& p) const { return center.dist2(p) <= radius * radius; }
};

/// Axis-aligned rectangle given by its top-left (min x, min y) and bottom-right corners.
struct Rect {
  Vec2 min{};
  Vec2 max{};
  static Rect from_center(Vec2 c, double length, double width) {
    return {{c.x - length / 2, c.y - width / 2}, {c.x + length / 2, c.y + width / 2}};
  }
  [[nodiscard]] bool contains(const Vec2& p) const {
    return p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y;
  }
  [[nodiscard]] Vec2 clamp(const Vec2& p) const {
    return {std::clamp(p.x, min.x, max.x), std::clamp(p.y, min.y, max.y)};
  }
  [[nodiscard]] Vec2 center() const { return (min + max) * 0.5; }
};

struct Segment {
  Vec2 a{};
  Vec2 b{};
  /// The point of the segment closest to p.
  [[nodiscard]] Vec2 closest_point(const Vec2& p) const {
    const Vec2 d = b - a;
    const double l2 = d.length2();
    if (l2 == 0.0) return a;
    const double t = std::clamp((p - a).dot(d) / l2, 0.0, 1.0);
    return a + d * t;
  }
  [[nodiscard]] double dist(const Vec2& p) const { return closest_point(p).dist(p); }
  /// Intersection point with another segment, if they cross.
  [[nodiscard]] std::optional<Vec2> intersection(const Segment& o) const {
    const Vec2 r = b - a, s = o.b - o.a;
    const double denom = r.cross(s);
    if (denom == 0.0) return std::nullopt;
    const double t = (o.a - a).cross(s) / denom;
    const double u = (o.a - a).cross(r) / denom;
    if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
    return a + r * t;
  }
};

}  // namespace unison
