// Kicking skills: single and two-kick plans, hold, stop, dribble, pass, shoot, clear.
#include <algorithm>
#include <cmath>

#include "unison/model/pitch.hpp"
#include "unison/sim/physics.hpp"
#include "unison/skills/skills.hpp"

namespace unison::skills {
namespace {

double rate_of(const SkillContext& c) { return sim::kick_power_rate(c.self, c.ball.pos, c.type(), c.sp()); }
/// [m/cycle^2] the largest acceleration one kick can give now.
double max_accel(const SkillContext& c) {
  return std::min(c.sp().ball_accel_max, c.sp().maxpower * rate_of(c));
}
bool kickable(const SkillContext& c) { return sim::ball_kickable(c.self, c.ball, c.type(), c.sp()); }

/// The kick that turns the ball velocity into `vel` (nullopt beyond one kick's reach).
std::optional<Kick> kick_for_velocity(const SkillContext& c, const Vec2& vel) {
  const double rate = rate_of(c);
  if (rate <= 0.0) return std::nullopt;
  const Vec2 a = vel - c.ball.vel;
  const double need = a.length();
  if (need > max_accel(c) + 1e-9) return std::nullopt;
  const double power = std::min(c.sp().maxpower, need / rate);
  return Kick{power, (a.dir() - c.self.body).deg()};
}

/// Whether `k` gives the ball velocity `vel` after the step: false when the ball ends up in the
/// player (rcssserver's collision multiplies its velocity by -0.1) or the cap cuts it.
bool kick_lands(const SkillContext& c, const Kick& k, const Vec2& vel) {
  SkillContext s = c;
  simulate_cycle(s, BodyCommand{k});
  return s.ball.vel.dist(vel * c.sp().ball_decay) < 1e-3 + 0.01 * vel.length();
}

}  // namespace

double max_kick_speed(const SkillContext& c, Angle dir) {
  if (!kickable(c)) return 0.0;
  // Largest s with |s*u - v0| <= A.
  const Vec2 u = Vec2::polar(1.0, dir);
  const Vec2& v0 = c.ball.vel;
  const double a = max_accel(c);
  const double b = u.dot(v0);
  const double disc = a * a - v0.length2() + b * b;
  if (disc < 0.0) return 0.0;
  return std::clamp(b + std::sqrt(disc), 0.0, c.sp().ball_speed_max);
}

std::optional<KickPlan> kick_to(const SkillContext& c, const Vec2& target, double speed) {
  if (!kickable(c)) return std::nullopt;
  speed = std::clamp(speed, 0.0, c.sp().ball_speed_max);
  const Angle dir = (target - c.ball.pos).dir();
  if (auto k = kick_for_velocity(c, Vec2::polar(speed, dir)); k && kick_lands(c, *k, Vec2::polar(speed, dir)))
    return KickPlan{*k, 1, speed, true};

  // Two kicks: first put the ball where the second can reach the speed. Candidates on rings
  // around where the player will be next cycle, each checked by stepping core/sim.
  const auto& sp = c.sp();
  const double kickable_r = c.type().kickable_area(sp.ball_size);
  const double inner = c.type().player_size + sp.ball_size + 0.15;
  const Vec2 me_next = c.self.pos + c.self.vel;
  std::optional<KickPlan> best;
  for (double r : {inner, 0.5 * (inner + kickable_r - 0.15), kickable_r - 0.15}) {
    for (int i = 0; i < 24; ++i) {
      const Vec2 q = me_next + Vec2::polar(r, Angle::deg(15.0 * i));
      const Vec2 a1 = q - c.ball.pos - c.ball.vel;  // ball at q after the step
      if (a1.length() > max_accel(c)) continue;
      auto k1 = kick_for_velocity(c, c.ball.vel + a1);
      if (!k1) continue;
      SkillContext s = c;
      simulate_cycle(s, BodyCommand{*k1});
      if (!kickable(s)) continue;
      const Angle d2 = (target - s.ball.pos).dir();
      const double got = std::min(speed, max_kick_speed(s, d2));
      auto k2 = kick_for_velocity(s, Vec2::polar(got * 0.9999, d2));
      if (!k2 || !kick_lands(s, *k2, Vec2::polar(got * 0.9999, d2))) continue;
      if (!best || got > best->speed + 1e-9) best = KickPlan{*k1, 2, got, got >= speed - 1e-6};
    }
  }
  double single = max_kick_speed(c, dir);
  auto k = kick_for_velocity(c, Vec2::polar(single * 0.9999, dir));
  if (k && !kick_lands(c, *k, Vec2::polar(single * 0.9999, dir))) k.reset(), single = 0.0;
  // A best-effort second kick is worth it only for a clear gain (re-planning after it may find yet
  // another, so a small gain would chain kicks).
  if (best && (best->reaches_speed || best->speed > std::min(single, speed) + 0.3 || !k)) return best;
  if (k) return KickPlan{*k, 1, single, false};
  return best;
}

std::optional<Kick> stop_ball(const SkillContext& c) {
  if (!kickable(c)) return std::nullopt;
  return kick_for_velocity(c, Vec2{});
}

std::optional<Kick> hold_ball(const SkillContext& c, std::optional<Vec2> threat, const SkillParams& sk) {
  if (!kickable(c)) return std::nullopt;
  const Vec2 me_next = c.self.pos + c.self.vel;
  const Angle away = threat ? (me_next - *threat).dir() : c.self.body;
  const double r = sk.hold_radius * c.type().kickable_area(c.sp().ball_size);
  const Vec2 q = me_next + Vec2::polar(r, away);
  // Ball at q after the step: the step moves it by its new velocity v + a = q - pos.
  if (auto k = kick_for_velocity(c, q - c.ball.pos)) return k;
  return stop_ball(c);
}

std::optional<BodyCommand> dribble(const SkillContext& c, const Vec2& target, const SkillParams& sk) {
  const Angle dir = (target - c.self.pos).dir();
  if (kickable(c)) {
    if (std::fabs((dir - c.self.body).deg()) > 40.0 && c.ball.vel.length() < 0.3)
      return BodyCommand{turn_to_dir(c, dir)};
    if (auto p = kick_to(c, c.ball.pos + Vec2::polar(10.0, dir), sk.dribble_speed))
      return BodyCommand{p->first};
    return std::nullopt;
  }
  if (auto ip = plan_intercept(c, sk)) return ip->first;
  return go_to_point(c, c.ball.pos, 0.5);
}

double pass_speed(double distance, const ServerParams& sp, const SkillParams& sk) {
  // Speeds s, s d, s d^2 ... down to v_end cover (s - v_end) / (1 - d).
  return std::min(sp.ball_speed_max, distance * (1.0 - sp.ball_decay) + sk.pass_end_speed);
}

std::optional<KickPlan> pass(const SkillContext& c, const Vec2& receiver, const SkillParams& sk) {
  return kick_to(c, receiver, pass_speed(c.ball.pos.dist(receiver), c.sp(), sk));
}

Vec2 shoot_target(const ServerParams& sp, Side attack, std::optional<Vec2> goalie) {
  const double x = attack == Side::Right ? -Pitch::kHalfLength : Pitch::kHalfLength;
  const double half = sp.goal_width / 2.0 - 1.0;
  if (!goalie) return {x, 0.0};
  Vec2 best{x, 0.0};
  double best_d = -1.0;
  for (double y = -half; y <= half + 1e-9; y += 0.5) {
    const double d = goalie->dist({x, y});
    if (d > best_d) best_d = d, best = {x, y};
  }
  return best;
}

std::optional<KickPlan> shoot(const SkillContext& c, Side attack, std::optional<Vec2> goalie) {
  return kick_to(c, shoot_target(c.sp(), attack, goalie), c.sp().ball_speed_max);
}

std::optional<KickPlan> clear_ball(const SkillContext& c, Side attack) {
  const double s = attack == Side::Right ? -1.0 : 1.0;
  const Vec2 target = c.self.pos + Vec2{s * 30.0, c.self.pos.y >= 0.0 ? 15.0 : -15.0};
  return kick_to(c, target, c.sp().ball_speed_max);
}

}  // namespace unison::skills
