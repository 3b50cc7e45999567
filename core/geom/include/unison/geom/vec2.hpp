#pragma once
// Vec2: a 2-D vector [m or m/cycle], rcssserver frame (x towards the right goal, y down).
// A plain struct (cheap, aggregate, constexpr); to_eigen()/from_eigen() bridge to Eigen where
// linear algebra is the point (self-localization, learning).

#include <Eigen/Core>
#include <cmath>

#include "unison/geom/angle.hpp"

namespace unison {

struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  static Vec2 polar(double r, Angle dir) { return {r * dir.cos(), r * dir.sin()}; }

  /// sqrt(x^2 + y^2) as rcssserver's PVector::r() (not std::hypot: several times slower, and a
  /// last-bit difference from the server's arithmetic).
  [[nodiscard]] double length() const { return std::sqrt(x * x + y * y); }
  [[nodiscard]] double length2() const { return x * x + y * y; }
  [[nodiscard]] double dist(const Vec2& o) const { return (*this - o).length(); }
  [[nodiscard]] double dist2(const Vec2& o) const { return (*this - o).length2(); }
  /// Direction of the vector; 0 for the zero vector (as rcssserver's PVector::th()).
  [[nodiscard]] Angle dir() const { return (x == 0.0 && y == 0.0) ? Angle{} : Angle::rad(std::atan2(y, x)); }
  [[nodiscard]] double dot(const Vec2& o) const { return x * o.x + y * o.y; }
  [[nodiscard]] double cross(const Vec2& o) const { return x * o.y - y * o.x; }
  [[nodiscard]] Vec2 rotated(Angle a) const {
    const double c = a.cos(), s = a.sin();
    return {x * c - y * s, x * s + y * c};
  }
  /// Scaled to the given length (unchanged if zero).
  [[nodiscard]] Vec2 with_length(double len) const {
    const double l = length();
    return l > 0.0 ? Vec2{x * len / l, y * len / l} : *this;
  }

  Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  Vec2 operator-() const { return {-x, -y}; }
  Vec2 operator*(double k) const { return {x * k, y * k}; }
  Vec2 operator/(double k) const { return {x / k, y / k}; }
  Vec2& operator+=(const Vec2& o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  Vec2& operator-=(const Vec2& o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  Vec2& operator*=(double k) {
    x *= k;
    y *= k;
    return *this;
  }
  friend Vec2 operator*(double k, const Vec2& v) { return v * k; }
  friend bool operator==(const Vec2&, const Vec2&) = default;

  [[nodiscard]] Eigen::Vector2d to_eigen() const { return {x, y}; }
  static Vec2 from_eigen(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
};

}  // namespace unison
