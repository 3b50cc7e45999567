#pragma once
// Angle: a direction, stored in radians, normalized to (-pi, pi].
// The protocol speaks degrees; rcssserver computes in radians. Frame: rcssserver's (x right,
// y down), so positive angles turn clockwise on the monitor ("negative = left").

#include <cmath>
#include <numbers>

namespace unison {

class Angle {
 public:
  constexpr Angle() = default;
  static Angle rad(double r) { return Angle(normalize_rad(r)); }
  static Angle deg(double d) { return Angle(normalize_rad(d * std::numbers::pi / 180.0)); }

  [[nodiscard]] constexpr double rad() const { return rad_; }
  [[nodiscard]] constexpr double deg() const { return rad_ * 180.0 / std::numbers::pi; }
  [[nodiscard]] double cos() const { return std::cos(rad_); }
  [[nodiscard]] double sin() const { return std::sin(rad_); }
  [[nodiscard]] double abs_deg() const { return std::fabs(deg()); }

  Angle operator+(Angle o) const { return rad(rad_ + o.rad_); }
  Angle operator-(Angle o) const { return rad(rad_ - o.rad_); }
  Angle operator-() const { return rad(-rad_); }
  Angle& operator+=(Angle o) { return *this = *this + o; }
  Angle& operator-=(Angle o) { return *this = *this - o; }
  friend bool operator==(Angle a, Angle b) = default;

  /// Normalizes to (-pi, pi] as rcssserver's normalize_angle does.
  static double normalize_rad(double r) {
    if (std::fabs(r) > 2.0 * std::numbers::pi) r = std::fmod(r, 2.0 * std::numbers::pi);
    while (r > std::numbers::pi) r -= 2.0 * std::numbers::pi;
    while (r <= -std::numbers::pi) r += 2.0 * std::numbers::pi;
    return r;
  }
  /// Normalizes degrees to (-180, 180].
  static double normalize_deg(double d) {
    if (std::fabs(d) > 360.0) d = std::fmod(d, 360.0);
    while (d > 180.0) d -= 360.0;
    while (d <= -180.0) d += 360.0;
    return d;
  }

 private:
  constexpr explicit Angle(double r) : rad_(r) {}
  double rad_ = 0.0;
};

inline double deg_to_rad(double d) { return d * std::numbers::pi / 180.0; }
inline double rad_to_deg(double r) { return r * 180.0 / std::numbers::pi; }

}  // namespace unison
