#include <algorithm>
#include <cmath>

#include "unison/base/rng.hpp"
#include "unison/model/pitch.hpp"
#include "unison/sim/closed_form.hpp"
#include "unison/sim/physics.hpp"
#include "unison/skills/skills.hpp"

namespace unison::skills {

// ------------------------------------------------------------------------------ moving

void simulate_cycle(SkillContext& c, const std::optional<BodyCommand>& cmd) {
  ZeroNoiseRng rng;
  sim::WorldState w;
  w.mode = c.mode;
  w.ball = c.ball;
  w.players.push_back(c.self);
  if (cmd) sim::apply_command(w, 0, *cmd, c.prm, rng);
  sim::advance(w, c.prm, rng);
  c.self = w.players.front();
  c.ball = w.ball;
}

namespace {
Turn turn_by(const SkillContext& c, double angle_deg) {
  // rcssserver: actual turn = moment / (1 + inertia_moment * |vel|).
  const double moment = angle_deg * (1.0 + c.type().inertia_moment * c.self.vel.length());
  return Turn{std::clamp(moment, c.sp().minmoment, c.sp().maxmoment)};
}
}  // namespace

Turn turn_to_point(const SkillContext& c, const Vec2& target) {
  const Vec2 next = c.self.pos + c.self.vel;
  return turn_by(c, ((target - next).dir() - c.self.body).deg());
}

Turn turn_to_dir(const SkillContext& c, Angle dir) { return turn_by(c, (dir - c.self.body).deg()); }

std::optional<BodyCommand> go_to_point(const SkillContext& c, const Vec2& target, double tolerance,
                                       double max_power, const SkillParams& sk) {
  const Vec2 next = c.self.pos + c.self.vel;  // where the player drifts to without a command
  const Vec2 rel = target - next;
  const double d = rel.length();
  if (d < tolerance) return std::nullopt;
  const double diff = (rel.dir() - c.self.body).deg();
  const double allowed = std::max(sk.turn_min_angle, rad_to_deg(std::atan2(tolerance, d)));
  if (std::fabs(diff) > allowed) return BodyCommand{turn_by(c, diff)};
  // Dash only as hard as needed to arrive: accel = power * dash_power_rate * effort, along the body.
  const double along = rel.dot(Vec2::polar(1.0, c.self.body));
  const double rate = c.type().dash_power_rate * std::max(0.1, c.self.effort);
  const double power = std::clamp(along / rate, 0.0, max_power);
  return BodyCommand{Dash{power}};
}

std::optional<BodyCommand> go_to_pose(const SkillContext& c, const Vec2& target, Angle body, double tolerance,
                                      double angle_tolerance_deg, double max_power, const SkillParams& sk) {
  if (auto cmd = go_to_point(c, target, tolerance, max_power, sk)) return cmd;
  if (std::fabs((body - c.self.body).deg()) > angle_tolerance_deg) return BodyCommand{turn_to_dir(c, body)};
  return std::nullopt;
}

// --------------------------------------------------------------------------- intercept

std::optional<InterceptPlan> plan_intercept(const SkillContext& c, const SkillParams& sk) {
  const auto& sp = c.sp();
  const auto& type = c.type();
  if (sim::ball_kickable(c.self, c.ball, type, sp))
    return InterceptPlan{0, c.ball.pos, c.ball.pos, std::nullopt};
  const double kickable = type.kickable_area(sp.ball_size);
  const double tol = kickable * sk.intercept_tolerance;
  // The free ball's trajectory, by the same step the server uses.
  std::vector<Vec2> traj;
  traj.reserve(static_cast<std::size_t>(sk.intercept_max_cycles) + 1);
  {
    ZeroNoiseRng rng;
    BallState b = c.ball;
    traj.push_back(b.pos);
    for (int i = 0; i < sk.intercept_max_cycles; ++i) {
      sim::move_ball(b, sp, rng);
      traj.push_back(b.pos);
    }
  }
  const double v0 = c.self.vel.length();
  for (int n = 1; n <= sk.intercept_max_cycles; ++n) {
    const Vec2& target = traj[static_cast<std::size_t>(n)];
    // Lower bound: running straight without turning.
    const double need = c.self.pos.dist(target) - kickable;
    if (need > 0.0 && sim::player_dash_distance(type, sp, n, v0) + v0 < need) continue;
    SkillContext s = c;
    std::optional<BodyCommand> first;
    for (int k = 1; k <= n; ++k) {
      auto cmd = go_to_point(s, target, tol, 100.0, sk);
      if (k == 1) first = cmd;
      simulate_cycle(s, cmd);
      if (sim::ball_kickable(s.self, s.ball, type, sp)) return InterceptPlan{k, s.ball.pos, target, first};
    }
  }
  return std::nullopt;
}

std::optional<int> estimate_reach_cycles(const PlayerType& type, const ServerParams& sp, const Vec2& pos,
                                         const BallState& ball, int max_cycles, double extra_cycles) {
  const double kickable = type.kickable_area(sp.ball_size);
  for (int n = 0; n <= max_cycles; ++n) {
    const Vec2 bp = sim::ball_position_after(ball, n, sp.ball_decay);
    const double d = pos.dist(bp) - kickable;
    if (d <= 0.0) return n;
    const auto cyc = sim::cycles_for_player_to_reach(type, sp, d, 0.0, max_cycles);
    if (cyc && *cyc + extra_cycles <= n) return n;
  }
  return std::nullopt;
}

// ------------------------------------------------------------------------------ tackle

std::optional<Tackle> tackle(const SkillContext& c, const Vec2& target, const SkillParams& sk) {
  const auto fail = sim::tackle_fail_probability(c.self, c.ball.pos, c.sp(), false);
  if (!fail || 1.0 - std::min(1.0, *fail) < sk.min_tackle_probability) return std::nullopt;
  return Tackle{((target - c.ball.pos).dir() - c.self.body).deg(), false};
}

// ------------------------------------------------------------------------------- goalie

std::optional<Catch> goalie_catch(const SkillContext& c, const SkillParams& sk) {
  if (!sim::catch_allowed(c.self, c.mode)) return std::nullopt;
  const double dir = ((c.ball.pos - c.self.pos).dir() - c.self.body).deg();
  if (dir < c.sp().min_catch_angle || dir > c.sp().max_catch_angle) return std::nullopt;
  if (sim::catch_probability(c.self, c.ball.pos, dir, c.type(), c.sp()) < sk.min_catch_probability)
    return std::nullopt;
  return Catch{dir};
}

Vec2 goalie_position(const Vec2& ball, Side own) {
  const Vec2 g = Pitch::goal_center(own);
  const Vec2 v = ball - g;
  // Out from the goal line by 1 m plus a tenth of the ball's distance, at most 5 m (narrows the angle).
  const double r = 1.0 + std::min(4.0, v.length() / 10.0);
  Vec2 p = g + (v.length() > 1e-6 ? v.with_length(r) : Vec2{own == Side::Right ? -r : r, 0.0});
  const double xl = Pitch::kHalfLength - 0.8;
  p.x = std::clamp(p.x, -xl, xl);
  p.y = std::clamp(p.y, -8.0, 8.0);
  return p;
}

// ---------------------------------------------------------------------------- neck/view

Angle body_after(const SkillContext& c, const std::optional<BodyCommand>& cmd) {
  if (cmd)
    if (const auto* t = std::get_if<Turn>(&*cmd))
      return c.self.body + Angle::rad(sim::turn_angle_rad(t->moment, c.self.vel.length(), c.type(), c.sp()));
  return c.self.body;
}

TurnNeck neck_to_point(const SkillContext& c, Angle body_next, const Vec2& point) {
  const Vec2 next = c.self.pos + c.self.vel;
  const double want =
      std::clamp(((point - next).dir() - body_next).deg(), c.sp().minneckang, c.sp().maxneckang);
  return TurnNeck{want - c.self.neck.deg()};
}

TurnNeck neck_scan(const SkillContext& c, Angle /*body_next*/, Cycle time) {
  static constexpr double kTargets[4] = {-60.0, 0.0, 60.0, 0.0};
  const double want = std::clamp(kTargets[((time % 4) + 4) % 4], c.sp().minneckang, c.sp().maxneckang);
  return TurnNeck{want - c.self.neck.deg()};
}

ViewWidth choose_view_width(std::optional<double> ball_dist, int ball_age, bool kick_soon) {
  if (!ball_dist || ball_age > 5) return ViewWidth::Wide;
  if (*ball_dist < 12.0 && ball_age <= 2) return ViewWidth::Narrow;
  if (kick_soon && *ball_dist < kWatchKickDist && ball_age <= 2) return ViewWidth::Narrow;
  return ViewWidth::Normal;
}

}  // namespace unison::skills
