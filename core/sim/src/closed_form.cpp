// Closed forms of the noise-free movement (geometric series of the decay).

#include "unison/sim/closed_form.hpp"

#include <algorithm>
#include <cmath>

namespace unison::sim {

double ball_travel_distance(double speed, int n, double d) {
  if (n <= 0) return 0.0;
  return speed * (1.0 - std::pow(d, n)) / (1.0 - d);
}

double ball_final_distance(double speed, double d) { return speed / (1.0 - d); }

Vec2 ball_velocity_after(const BallState& ball, int n, double d) {
  return ball.vel * std::pow(d, std::max(n, 0));
}

Vec2 ball_position_after(const BallState& ball, int n, double d) {
  if (n <= 0) return ball.pos;
  return ball.pos + ball.vel * ((1.0 - std::pow(d, n)) / (1.0 - d));
}

std::optional<int> cycles_for_ball_to_travel(double speed, double distance, double d) {
  if (distance <= 0.0) return 0;
  if (speed <= 0.0) return std::nullopt;
  const double ratio = 1.0 - distance * (1.0 - d) / speed;  // = d^n
  if (ratio <= 0.0) return std::nullopt;
  int n = static_cast<int>(std::ceil(std::log(ratio) / std::log(d) - 1e-12));
  n = std::max(n, 1);
  // Guard the rounding of the logarithms: make n the first cycle with travel >= distance.
  while (n > 1 && ball_travel_distance(speed, n - 1, d) >= distance) --n;
  while (ball_travel_distance(speed, n, d) < distance) ++n;
  return n;
}

double ball_speed_for_distance(double distance, int n, double d) {
  if (n <= 0) return 0.0;
  return distance * (1.0 - d) / (1.0 - std::pow(d, n));
}

double player_dash_distance(const PlayerType& type, const ServerParams& sp, int n, double v0, double power,
                            double effort) {
  // Straight forward dash: accel = power * dash_power_rate * effort (capped at player_accel_max),
  // speed capped at player_speed_max, then move and decay -- the step's order.
  const double a = std::min(std::clamp(power, 0.0, sp.max_dash_power) * type.dash_power_rate * effort,
                            sp.player_accel_max);
  double v = v0, dist = 0.0;
  for (int i = 0; i < n; ++i) {
    if (a != 0.0) v = std::min(v + a, type.player_speed_max);
    dist += v;
    v *= type.player_decay;
  }
  return dist;
}

std::optional<int> cycles_for_player_to_reach(const PlayerType& type, const ServerParams& sp, double distance,
                                              double v0, int max_cycles, double power, double effort) {
  const double a = std::min(std::clamp(power, 0.0, sp.max_dash_power) * type.dash_power_rate * effort,
                            sp.player_accel_max);
  double v = v0, dist = 0.0;
  if (distance <= 0.0) return 0;
  for (int i = 1; i <= max_cycles; ++i) {
    if (a != 0.0) v = std::min(v + a, type.player_speed_max);
    dist += v;
    v *= type.player_decay;
    if (dist >= distance) return i;
  }
  return std::nullopt;
}

}  // namespace unison::sim
