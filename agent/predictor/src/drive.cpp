#include "unison/predictor/drive.hpp"

#include <algorithm>
#include <cmath>

namespace unison::predictor {
namespace {

bool is_moving(const TargetState& t, const DriveParams& p) { return t.speed >= p.moving_speed; }

}  // namespace

bool state_reached(const skills::SkillContext& c, const TargetState& t, const DriveParams& p) {
  if (!is_moving(t, p)) {
    return !skills::go_to_pose(c, t.pos, t.body, p.pos_tolerance, p.angle_tolerance_deg).has_value();
  }
  const Vec2 u = Vec2::polar(1.0, t.body);
  // Distance covered per cycle is vel / decay (rcssserver decays after the move).
  const double per_cycle = c.self.vel.length() / std::max(0.05, c.type().player_decay);
  const double tol = std::max(p.pos_tolerance, 0.6 * per_cycle);
  return c.self.pos.dist(t.pos) < tol && std::fabs((c.self.body - t.body).deg()) <= p.angle_tolerance_deg &&
         c.self.vel.dot(u) >= t.speed - p.speed_tolerance;
}

double run_in_distance(const PlayerType& type, const ServerParams& sp, double speed, const DriveParams& p) {
  // rcssserver's step: vel += accel (capped at player_speed_max); pos += vel; vel *= decay.
  const double accel = sp.max_dash_power * type.dash_power_rate * type.effort_max;
  double vel = 0.0, dist = 0.0;
  for (int i = 0; i < 50 && vel < speed; ++i) {
    vel = std::min(vel + accel, type.player_speed_max);
    dist += vel;
    vel *= type.player_decay;
  }
  return dist + p.run_in_margin;
}

std::optional<BodyCommand> drive_to_state(const skills::SkillContext& c, const TargetState& t,
                                          const DriveParams& p) {
  if (!is_moving(t, p)) return skills::go_to_pose(c, t.pos, t.body, p.pos_tolerance, p.angle_tolerance_deg);
  if (state_reached(c, t, p)) return std::nullopt;
  const Vec2 u = Vec2::polar(1.0, t.body);
  const Vec2 rel = c.self.pos - t.pos;
  const double along = rel.dot(u);  // < 0: behind the target on its line
  const double lateral = std::fabs(rel.cross(u));
  // The run-in corridor: behind the target, inside a narrow cone around its line.
  const bool on_run_in = along < 0.0 && lateral < std::max(p.pos_tolerance, p.run_in_cone * -along);
  if (!on_run_in) {
    const Vec2 run_in_point = t.pos - u * run_in_distance(c.type(), c.sp(), t.speed, p);
    if (auto cmd = skills::go_to_point(c, run_in_point, p.pos_tolerance)) return cmd;
    if (std::fabs((c.self.body - t.body).deg()) > p.angle_tolerance_deg) {
      return BodyCommand{skills::turn_to_dir(c, t.body)};
    }
    return BodyCommand{Dash{c.sp().max_dash_power}};
  }
  // On the run-in: face the target orientation, then dash at full power with the dash direction
  // (rcssserver v13+ "(dash P D)") pointing at a point beyond the target on its line, so that the
  // lateral error shrinks without a turn (a turn would cost the speed) and the body stays aligned.
  if (std::fabs((c.self.body - t.body).deg()) > p.angle_tolerance_deg)
    return BodyCommand{skills::turn_to_dir(c, t.body)};
  const Vec2 aim = t.pos + u * p.run_in_aim_beyond;
  const Vec2 next = c.self.pos + c.self.vel;
  const double dir =
      std::clamp(((aim - next).dir() - c.self.body).deg(), -p.run_in_max_dash_dir, p.run_in_max_dash_dir);
  return BodyCommand{Dash{c.sp().max_dash_power, dir}};
}

}  // namespace unison::predictor
