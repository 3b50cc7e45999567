// Player commands: rcssserver Player::dash/turn/turn_neck/kick/tackle/goalieCatch/move and
// Leg::calcDashAccel / Player::applyDashEffect (player.cpp, leg.cpp).

#include <algorithm>
#include <cmath>

#include "unison/sim/physics.hpp"

namespace unison::sim {

namespace {

double clamp_moment_rad(double deg, const ServerParams& sp) {
  return std::clamp(deg, sp.minmoment, sp.maxmoment) * kDeg2Rad;
}

LegCommand dash_leg(double power, double dir, const ServerParams& sp) {
  LegCommand leg;
  leg.kind = LegCommand::Kind::Dash;
  leg.dash_power = normalize_dash_power(power, sp);
  leg.dash_dir = normalize_dash_dir(dir, sp);
  return leg;
}

// Leg::calcDashAccel: the acceleration one leg gives for the stamina it consumed.
Vec2 leg_dash_accel(const LegCommand& leg, double consumed, const PlayerState& p, const PlayerType& type,
                    const ServerParams& sp) {
  const double power = normalize_dash_power(leg.dash_power < 0.0 ? -consumed : consumed * 2.0, sp);
  const double rate = dash_dir_rate(leg.dash_dir, sp);
  double magnitude = std::fabs(p.effort * power * rate * type.dash_power_rate);
  if (p.pos.y < 0.0) {
    magnitude /=
        (p.id.side == Side::Right ? sp.slowness_on_top_for_right_team : sp.slowness_on_top_for_left_team);
  }
  Vec2 accel = polar(magnitude, normalize_angle_rad(p.body.rad() + leg.dash_dir * kDeg2Rad));
  if (power < 0.0) accel = -accel;
  return accel;
}

bool frozen(const PlayerState& p) { return p.command_done; }

double kick_rand_of(const PlayerState& p, const PlayerType& type, const ServerParams& sp) {
  double r = type.kick_rand;
  if (sp.team_actuator_noise) r *= (p.id.side == Side::Right ? sp.kick_rand_factor_r : sp.kick_rand_factor_l);
  return r;
}

double turn_rand_of(const PlayerState& p, const ServerParams& sp) {
  double r = sp.player_rand;
  if (sp.team_actuator_noise) r *= (p.id.side == Side::Right ? sp.prand_factor_r : sp.prand_factor_l);
  return r;
}

bool is_penalty_shootout(PlayMode m) {
  const int i = static_cast<int>(m);
  return i >= static_cast<int>(PlayMode::PenaltySetupLeft) &&
         i <= static_cast<int>(PlayMode::PenaltyScoreRight);
}

}  // namespace

double normalize_dash_power(double power, const ServerParams& sp) {
  return std::clamp(power, sp.min_dash_power, sp.max_dash_power);
}

double normalize_dash_dir(double dir_deg, const ServerParams& sp) {
  double dir = std::clamp(dir_deg, sp.min_dash_angle, sp.max_dash_angle);
  if (sp.dash_angle_step >= kEps) dir = sp.dash_angle_step * std::rint(dir / sp.dash_angle_step);
  return dir;
}

double dash_dir_rate(double dir_deg, const ServerParams& sp) {
  const double a = std::fabs(dir_deg);
  const double rate =
      a > 90.0 ? sp.back_dash_rate - (sp.back_dash_rate - sp.side_dash_rate) * (1.0 - (a - 90.0) / 90.0)
               : sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - a / 90.0);
  return std::clamp(rate, 0.0, 1.0);
}

bool apply_dash(PlayerState& p, const Dash& cmd, const ServerParams& sp) {
  if (!cmd.bipedal()) {
    if (frozen(p)) return false;
    const double dir = cmd.dir.value_or(0.0);
    if (p.left_leg.kind == LegCommand::Kind::None) p.left_leg = dash_leg(cmd.power, dir, sp);
    if (p.right_leg.kind == LegCommand::Kind::None) p.right_leg = dash_leg(cmd.power, dir, sp);
    p.command_done = true;
    return true;
  }
  // Bipedal form: Player::dashLeftLeg/dashRightLeg check only the leg, not M_command_done.
  bool taken = false;
  if (cmd.left && p.left_leg.kind == LegCommand::Kind::None) {
    p.left_leg = dash_leg(cmd.left->power, cmd.left->dir, sp);
    taken = true;
  }
  if (cmd.right && p.right_leg.kind == LegCommand::Kind::None) {
    p.right_leg = dash_leg(cmd.right->power, cmd.right->dir, sp);
    taken = true;
  }
  if (taken) p.command_done = true;
  return taken;
}

bool apply_dash_effect(PlayerState& p, const PlayerType& type, const ServerParams& sp, Rng& rng) {
  using K = LegCommand::Kind;
  if (p.left_leg.kind != K::Dash && p.right_leg.kind != K::Dash) return false;
  ++p.counts.dash;  // also for a powerless dash such as (dash -100) with min_dash_power 0

  const double left_power = p.left_leg.kind == K::Dash ? p.left_leg.dash_power : 0.0;
  const double right_power = p.right_leg.kind == K::Dash ? p.right_leg.dash_power : 0.0;
  double left_cost = left_power < 0.0 ? -left_power : left_power * 0.5;
  double right_cost = right_power < 0.0 ? -right_power : right_power * 0.5;
  double cost = left_cost + right_cost;
  if (cost < 1.0e-5) return true;  // no effect

  cost = std::min(cost, p.stamina + type.extra_stamina);
  // rcssserver quirk (Player::applyDashEffect): the right share is computed with the ALREADY
  // rescaled left share, so with too little stamina the legs get different power and a straight
  // (dash 100) turns the player clockwise (stamina_long, from about cycle 146).
  left_cost = cost * left_cost / (left_cost + right_cost);
  right_cost = cost * right_cost / (left_cost + right_cost);

  const Vec2 left_accel = leg_dash_accel(p.left_leg, left_cost, p, type, sp);
  const Vec2 right_accel = leg_dash_accel(p.right_leg, right_cost, p, type, sp);
  const Vec2 body_unit = polar(1.0, p.body.rad());
  const Vec2 vel_l = p.vel + left_accel;
  const Vec2 vel_r = p.vel + right_accel;
  const double vel_l_body = body_unit.x * vel_l.x + body_unit.y * vel_l.y;
  const double vel_r_body = body_unit.x * vel_r.x + body_unit.y * vel_r.y;
  const Vec2 new_vel = (vel_r + vel_l) / 2.0;
  p.accel += new_vel - p.vel;

  // rcssserver quirk: the condition tests the LEFT leg twice, so a left-only bipedal dash turns
  // the player (+1 rad/cycle for (dash (l 100 0))) but a right-only one does not (dash_bipedal).
  if (p.left_leg.kind == K::Dash) {
    const double omega = (vel_l_body - vel_r_body) / (type.player_size * 2.0);
    const double r = turn_rand_of(p, sp);
    const double noise = r > 0.0 ? rng.uniform(-r, r) : 0.0;
    p.body = Angle::rad(normalize_angle_rad(p.body.rad() + (1.0 + noise) * omega));
  }
  p.stamina = std::max(0.0, p.stamina - cost);
  return true;
}

double turn_angle_rad(double moment_deg, double speed, const PlayerType& type, const ServerParams& sp) {
  return clamp_moment_rad(moment_deg, sp) / (1.0 + type.inertia_moment * speed);
}

bool apply_turn(PlayerState& p, const Turn& cmd, const PlayerType& type, const ServerParams& sp, Rng& rng) {
  if (frozen(p)) return false;
  if (p.left_leg.kind == LegCommand::Kind::None) p.left_leg.kind = LegCommand::Kind::Turn;
  if (p.right_leg.kind == LegCommand::Kind::None) p.right_leg.kind = LegCommand::Kind::Turn;
  const double r = turn_rand_of(p, sp);
  const double noise = r > 0.0 ? rng.uniform(-r, r) : 0.0;
  p.body = Angle::rad(normalize_angle_rad(p.body.rad() + (1.0 + noise) * clamp_moment_rad(cmd.moment, sp) /
                                                             (1.0 + type.inertia_moment * length(p.vel))));
  ++p.counts.turn;
  p.command_done = true;
  return true;
}

bool apply_turn_neck(PlayerState& p, const TurnNeck& cmd, const ServerParams& sp) {
  if (p.turn_neck_done) return false;
  const double moment = std::clamp(cmd.moment, sp.minneckmoment, sp.maxneckmoment) * kDeg2Rad;
  p.neck = Angle::rad(std::clamp(p.neck.rad() + moment, sp.minneckang * kDeg2Rad, sp.maxneckang * kDeg2Rad));
  ++p.counts.turn_neck;
  p.turn_neck_done = true;
  return true;
}

bool ball_kicks_allowed(PlayMode m) {
  return m != PlayMode::BeforeKickOff && m != PlayMode::TimeOver && !is_stoppage(m);
}

bool ball_kickable(const PlayerState& p, const BallState& ball, const PlayerType& type,
                   const ServerParams& sp) {
  return p.pos.dist2(ball.pos) <= std::pow(type.kickable_area(sp.ball_size), 2);
}

namespace {
// |direction to the ball relative to the body| [rad] and distance between the surfaces [m].
void ball_offset(const PlayerState& p, const Vec2& ball_pos, const PlayerType& type, const ServerParams& sp,
                 double& dir_diff, double& dist_ball) {
  const Vec2 rpos = ball_pos - p.pos;
  dir_diff = std::fabs(normalize_angle_rad(heading(rpos) - p.body.rad()));
  dist_ball = length(rpos) - type.player_size - sp.ball_size;
}
}  // namespace

double kick_power_rate(const PlayerState& p, const Vec2& ball_pos, const PlayerType& type,
                       const ServerParams& sp) {
  double dir_diff = 0.0, dist_ball = 0.0;
  ball_offset(p, ball_pos, type, sp, dir_diff, dist_ball);
  return type.kick_power_rate * (1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / type.kickable_margin);
}

KickResult apply_kick(PlayerState& p, BallState& ball, const Kick& cmd, const PlayerType& type,
                      const ServerParams& sp, PlayMode mode, Rng& rng) {
  KickResult res;
  if (frozen(p)) return res;
  res.taken = true;
  p.command_done = true;
  p.commanded.kicked = true;
  const double power = std::clamp(cmd.power, sp.minpower, sp.maxpower);
  const double dir = clamp_moment_rad(cmd.dir, sp);
  if (!ball_kicks_allowed(mode) || !ball_kickable(p, ball, type, sp)) {
    p.commanded.kick_failed = true;
    return res;
  }
  double dir_diff = 0.0, dist_ball = 0.0;
  ball_offset(p, ball.pos, type, sp, dir_diff, dist_ball);
  const double eff_power =
      power * type.kick_power_rate * (1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / type.kickable_margin);
  Vec2 accel = polar(eff_power, dir + p.body.rad());
  // v12 kick noise: pos_rate, speed_rate in [0.5, 1].
  const double pos_rate = 0.5 + 0.25 * (dir_diff / kPi + dist_ball / type.kickable_margin);
  const double speed_rate = 0.5 + 0.5 * (length(ball.vel) / (sp.ball_speed_max * sp.ball_decay));
  const double max_rand = kick_rand_of(p, type, sp) * (power / sp.maxpower) * (pos_rate + speed_rate);
  accel += polar_noise(max_rand, rng);
  ball.accel += accel;
  ++p.counts.kick;
  res.kicked = true;
  res.accel = accel;
  res.effective_power_rate =
      type.kick_power_rate * (1.0 - 0.25 * dir_diff / kPi - 0.25 * dist_ball / type.kickable_margin);
  return res;
}

std::optional<double> tackle_fail_probability(const PlayerState& p, const Vec2& ball_pos,
                                              const ServerParams& sp, bool foul) {
  const Vec2 rel = rotate(ball_pos - p.pos, -p.body.rad());
  const double dist = rel.x > 0.0 ? sp.tackle_dist : sp.tackle_back_dist;
  if (std::fabs(dist) <= 1.0e-5) return std::nullopt;
  const double e = foul ? sp.foul_exponent : sp.tackle_exponent;
  return std::pow(std::fabs(rel.x) / dist, e) + std::pow(std::fabs(rel.y) / sp.tackle_width, e);
}

Vec2 tackle_accel(const PlayerState& p, const Vec2& ball_pos, double angle_deg, const ServerParams& sp) {
  const Vec2 rel = rotate(ball_pos - p.pos, -p.body.rad());
  const double angle = clamp_moment_rad(angle_deg, sp);
  double eff_power = (sp.max_back_tackle_power +
                      (sp.max_tackle_power - sp.max_back_tackle_power) * (1.0 - std::fabs(angle) / kPi)) *
                     sp.tackle_power_rate;
  eff_power *= 1.0 - 0.5 * (std::fabs(heading(rel)) / kPi);
  return polar(eff_power, angle + p.body.rad());
}

TackleResult apply_tackle(PlayerState& p, BallState& ball, const Tackle& cmd, bool opponent_can_kick,
                          const PlayerType& type, const ServerParams& sp, PlayMode mode, Rng& rng) {
  TackleResult res;
  if (frozen(p)) return res;
  res.taken = true;
  if (p.left_leg.kind == LegCommand::Kind::None) p.left_leg.kind = LegCommand::Kind::Tackle;
  if (p.right_leg.kind == LegCommand::Kind::None) p.right_leg.kind = LegCommand::Kind::Tackle;
  p.command_done = true;
  p.tackle_cycles = sp.tackle_cycles;  // frozen whatever the outcome
  ++p.counts.tackle;
  p.commanded.tackled = true;

  res.foul = cmd.foul.value_or(false) && opponent_can_kick;
  const std::optional<double> prob = tackle_fail_probability(p, ball.pos, sp, res.foul);
  if (!prob || *prob >= 1.0) {
    res.fail_probability = prob.value_or(1.0);
    p.commanded.tackle_failed = true;
    return res;
  }
  res.fail_probability = *prob;
  if (!rng.bernoulli(1.0 - *prob)) {
    p.commanded.tackle_failed = true;
    return res;
  }
  res.success = true;
  // rcssserver's list of modes in which a successful tackle does not move the ball is the kick
  // list without the catch faults.
  const bool moves_ball =
      ball_kicks_allowed(mode) || mode == PlayMode::CatchFaultLeft || mode == PlayMode::CatchFaultRight;
  if (!moves_ball) return res;
  if (res.foul) p.tackle_cycles = 0;
  Vec2 accel = tackle_accel(p, ball.pos, cmd.power_or_angle, sp);
  // Tackle noise: tackle_rand = kick_rand * tackle_rand_factor, power_rate 1 in the v12 model.
  const double pos_rate = 0.5 + 0.5 * (1.0 - *prob);
  const double speed_rate = 0.5 + 0.5 * (length(ball.vel) / (sp.ball_speed_max * sp.ball_decay));
  const double max_rand = kick_rand_of(p, type, sp) * sp.tackle_rand_factor * (pos_rate + speed_rate);
  accel += polar_noise(max_rand, rng);
  ball.accel += accel;
  res.accel = accel;
  res.ball_pushed = true;
  return res;
}

bool catch_allowed(const PlayerState& p, PlayMode mode) {
  return p.goalie && p.catch_ban <= 0 && (mode == PlayMode::PlayOn || is_penalty_shootout(mode));
}

namespace {
struct CatchGeometry {
  double l_max, l_min, width;
  Vec2 rel;  // ball in the catch-direction frame
  double angle;
};
CatchGeometry catch_geometry(const PlayerState& p, const Vec2& ball_pos, double dir_deg,
                             const PlayerType& type, const ServerParams& sp) {
  CatchGeometry g{};
  // Heterogeneous goalie (rcssserver 2009): the catch length stretches by catchable_area_l_stretch.
  const double delta = sp.catchable_area_l * (type.catchable_area_l_stretch - 1.0);
  g.l_max = sp.catchable_area_l + delta;
  g.l_min = sp.catchable_area_l - delta;
  g.width = sp.catchable_area_w;
  g.angle = p.body.rad() + clamp_moment_rad(std::clamp(dir_deg, sp.min_catch_angle, sp.max_catch_angle), sp);
  g.rel = rotate(ball_pos - p.pos, -g.angle);
  return g;
}
// RArea(center (l/2, 0), size (l, w)).inArea, inclusive.
bool in_catch_box(const Vec2& r, double l, double w) {
  return r.x >= 0.0 && r.x <= l && r.y >= -w * 0.5 && r.y <= w * 0.5;
}
}  // namespace

double catch_probability(const PlayerState& p, const Vec2& ball_pos, double dir_deg, const PlayerType& type,
                         const ServerParams& sp) {
  const CatchGeometry g = catch_geometry(p, ball_pos, dir_deg, type, sp);
  if (!in_catch_box(g.rel, g.l_max, g.width)) return 0.0;
  if (in_catch_box(g.rel, g.l_min, g.width)) return sp.catch_probability;
  const double prob =
      sp.catch_probability - sp.catch_probability * ((g.rel.x - g.l_min) / (g.l_max - g.l_min));
  return std::min(std::max(0.0, prob), 1.0);
}

CatchResult apply_catch(PlayerState& p, BallState& ball, const Catch& cmd, const PlayerType& type,
                        const ServerParams& sp, PlayMode mode, Rng& rng) {
  CatchResult res;
  if (frozen(p)) return res;
  res.taken = true;
  p.command_done = true;
  p.commanded.catch_attempted = true;
  if (!catch_allowed(p, mode)) {
    p.commanded.catch_failed = true;
    return res;
  }
  res.attempted = true;
  p.catch_ban = sp.catch_ban_cycle;  // any attempt past the checks starts the ban
  const CatchGeometry g = catch_geometry(p, ball.pos, cmd.dir, type, sp);
  if (!in_catch_box(g.rel, g.l_max, g.width)) {
    p.commanded.catch_failed = true;
    return res;
  }
  res.in_area = true;
  const double prob = catch_probability(p, ball.pos, cmd.dir, type, sp);
  if (rng.bernoulli(prob)) {
    // The goalie steps next to the ball and faces it (rcssserver moves the goalie, not the ball).
    Vec2 to_ball = ball.pos - p.pos;
    const double mag = length(to_ball) - (sp.ball_size + type.player_size);
    to_ball *= mag / std::max(length(to_ball), kEps);
    p.pos += to_ball;
    p.body = Angle::rad(heading(to_ball));
    p.vel = Vec2{};
    res.caught = true;
  } else {
    // Punch: the ball's velocity is mirrored about the catch direction.
    p.commanded.catch_failed = true;
    Vec2 v = rotate(ball.vel, -g.angle);
    v.x = -v.x;
    v = rotate(v, g.angle);
    ball.accel += v - ball.vel;
    res.punched = true;
  }
  ++p.counts.catch_;
  p.goalie_moves_since_catch = 0;
  return res;
}

MoveResult apply_move(PlayerState& p, const Move& cmd, const ServerParams& sp, PlayMode mode,
                      bool holds_ball) {
  MoveResult res;
  if (frozen(p)) return res;
  const double sign = p.id.side == Side::Right ? -1.0 : 1.0;
  if (mode == PlayMode::BeforeKickOff || mode == PlayMode::AfterGoalLeft ||
      mode == PlayMode::AfterGoalRight) {
    res.to_opponent_field =
        mode == PlayMode::BeforeKickOff && sp.forbid_kick_off_offside && cmd.x >= -sp.player_size;
    p.pos = Vec2{cmd.x * sign, cmd.y * sign};
    res.moved = true;
  } else if ((mode == PlayMode::FreeKickLeft || mode == PlayMode::FreeKickRight) && holds_ball) {
    if (sp.goalie_max_moves < 0 || p.goalie_moves_since_catch < sp.goalie_max_moves) {
      p.pos = Vec2{cmd.x * sign, cmd.y * sign};
      ++p.goalie_moves_since_catch;
      res.moved = true;
    } else {
      res.too_many_moves = true;  // rcssserver still counts the move and takes the command
    }
  } else {
    return res;  // ignored, the main command stays free
  }
  if (p.left_leg.kind == LegCommand::Kind::None) p.left_leg.kind = LegCommand::Kind::Move;
  if (p.right_leg.kind == LegCommand::Kind::None) p.right_leg.kind = LegCommand::Kind::Move;
  p.command_done = true;
  ++p.counts.move;
  res.taken = true;
  return res;
}

void reset_command_flags(PlayerState& p) {
  if (p.tackle_cycles > 0) --p.tackle_cycles;
  if (p.foul_cycles > 0) --p.foul_cycles;
  if (p.tackle_cycles == 0 && p.foul_cycles == 0) p.command_done = false;
  p.turn_neck_done = false;
  p.left_leg = LegCommand{};
  p.right_leg = LegCommand{};
}

void update_stamina(PlayerState& p, const PlayerType& type, const ServerParams& sp) {
  if (p.stamina <= sp.recover_dec_thr * sp.stamina_max) {
    if (p.recovery > sp.recover_min) p.recovery -= sp.recover_dec;
    if (p.recovery < sp.recover_min) p.recovery = sp.recover_min;
  }
  if (p.stamina <= sp.effort_dec_thr * sp.stamina_max) {
    if (p.effort > type.effort_min) p.effort -= sp.effort_dec;
    if (p.effort < type.effort_min) p.effort = type.effort_min;
  }
  if (p.stamina >= sp.effort_inc_thr * sp.stamina_max) {
    if (p.effort < type.effort_max) {
      p.effort += sp.effort_inc;
      if (p.effort > type.effort_max) p.effort = type.effort_max;
    }
  }
  double inc = std::min(p.recovery * type.stamina_inc_max, sp.stamina_max - p.stamina);
  if (sp.stamina_capacity >= 0.0 && inc > p.capacity) inc = p.capacity;
  p.stamina += inc;
  if (p.stamina > sp.stamina_max) p.stamina = sp.stamina_max;
  if (sp.stamina_capacity >= 0.0) {
    p.capacity -= inc;
    if (p.capacity < 0.0) p.capacity = 0.0;
  }
}

void recover_all(PlayerState& p, const PlayerType& type, const ServerParams& sp) {
  p.stamina = sp.stamina_max;
  p.recovery = 1.0;
  p.effort = type.effort_max;
  p.capacity = sp.stamina_capacity;
}

}  // namespace unison::sim
