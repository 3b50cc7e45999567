#include "execution.hpp"

#include <cmath>

#include "unison/decision/situation.hpp"
#include "unison/model/pitch.hpp"
#include "unison/predictor/drive.hpp"
#include "unison/sim/physics.hpp"

namespace unison {
namespace {

/// |angle from the body to the direction of `point`| [deg].
double off_body_deg(const skills::SkillContext& c, const Vec2& point) {
  return std::fabs(((point - c.self.pos).dir() - c.self.body).deg());
}

}  // namespace

OpponentsSeen opponents_seen(const WorldModel& wm, int max_age) {
  OpponentsSeen o;
  const Side us = wm.side();
  for (const auto& p : wm.players()) {
    if (p.side == us || p.age > max_age) continue;
    o.positions.push_back(p.pos);
    if (p.goalie && p.side == opposite(us)) o.goalie = p.pos;
  }
  return o;
}

std::vector<PassCandidate> pass_candidates(const WorldModel& wm, const Vec2& ball, const DecisionParams& dp) {
  std::vector<PassCandidate> out;
  for (const auto& p : wm.players()) {
    if (p.side != wm.side() || p.age > dp.teammate_max_age) continue;
    const double dist = p.pos.dist(ball);
    if (!(dist < dp.pass_min || dist > dp.pass_max)) out.push_back({&p, dist});
  }
  return out;
}

Execution::Execution(const PlayContext& ctx, Decision& d)
    : ctx_(ctx), p_(ctx.params), d_(d), c_(skill_context(ctx.wm)) {}

bool Execution::kickable() const { return sim::ball_kickable(c_.self, c_.ball, c_.type(), c_.sp()); }

bool Execution::kick(const std::optional<skills::KickPlan>& k, Action a) {
  if (!k) return false;
  d_.body = k->first;
  d_.action = a;
  return true;
}

bool Execution::shoot(const std::optional<Vec2>& goalie) {
  const Side us = ctx_.wm.side();
  if (!kick(skills::shoot(c_, us, goalie), Action::Shoot)) return false;
  d_.target = skills::shoot_target(c_.sp(), us, goalie);
  return true;
}

bool Execution::shoot_in_range(const std::optional<Vec2>& goalie) {
  return c_.self.pos.dist(opponent_goal(ctx_.wm.side())) < p_.shoot_dist && shoot(goalie);
}

bool Execution::pass(const Vec2& to, std::optional<Unum> receiver) {
  if (!kick(skills::pass(c_, to, p_.skills), Action::Pass)) return false;
  d_.target = to;
  d_.receiver = receiver;
  return true;
}

bool Execution::kick_forward(const Vec2& to) {
  if (!kick(skills::kick_to(c_, to, c_.sp().ball_speed_max), Action::KickForward)) return false;
  d_.target = to;
  return true;
}

bool Execution::dribble(const Vec2& to) {
  auto cmd = skills::dribble(c_, to, p_.skills);
  if (!cmd) return false;
  d_.body = *cmd;
  d_.action = Action::Dribble;
  d_.target = to;
  return true;
}

bool Execution::hold(const std::optional<Vec2>& threat) {
  auto k = skills::hold_ball(c_, threat, p_.skills);
  if (!k) return false;
  d_.body = *k;
  d_.action = Action::Hold;
  return true;
}

bool Execution::clear() { return kick(skills::clear_ball(c_, ctx_.wm.side()), Action::Clear); }

bool Execution::tackle() {
  auto t = skills::tackle(c_, opponent_goal(ctx_.wm.side()), p_.skills);
  if (!t) return false;
  d_.body = *t;
  d_.action = Action::Tackle;
  return true;
}

bool Execution::catch_ball(std::optional<int> max_ball_age) {
  const auto& ball = ctx_.wm.ball();
  auto k = skills::goalie_catch(c_, p_.skills);
  if (!k || !Pitch::penalty_area(ctx_.wm.side()).contains(ball.state.pos)) return false;
  if (max_ball_age && ball.pos_age > *max_ball_age) return false;
  d_.body = *k;
  d_.action = Action::Catch;
  return true;
}

bool Execution::intercept(bool face_ball) {
  auto plan = skills::plan_intercept(c_, p_.skills);
  if (!plan) return false;
  d_.my_reach = plan->cycles;
  d_.body = plan->first;
  d_.target = plan->point;
  d_.action = Action::Intercept;
  if (face_ball && !d_.body) d_.body = skills::turn_to_point(c_, c_.ball.pos);
  return true;
}

void Execution::chase(const Vec2& point) {
  d_.body = skills::go_to_point(c_, point, p_.chase_tolerance);
  d_.action = Action::Chase;
}

void Execution::search_ball() {
  d_.body = Turn{p_.search_turn};
  d_.action = Action::SearchBall;
}

bool Execution::search_or_defend_set_play() {
  if (!ctx_.wm.ball().known) {
    search_ball();
    return true;
  }
  const PlayMode mode = ctx_.wm.play_mode();
  const Side them = opposite(ctx_.wm.side());
  if (!is_kick_off_of(mode, them) && !is_set_play_of(mode, them)) return false;
  defend_set_play();
  return true;
}

void Execution::face_ball(double max_deg) {
  if (!d_.body && off_body_deg(c_, c_.ball.pos) > max_deg) d_.body = skills::turn_to_point(c_, c_.ball.pos);
}

void Execution::go_home(const Vec2& home, Action a) {
  const double dist = c_.self.pos.dist(home);
  const double power = c_.self.stamina < p_.low_stamina ? p_.dash_power_tired
                       : dist > p_.home_far             ? c_.sp().maxpower
                                                        : p_.dash_power_near;
  d_.target = home;
  d_.body = skills::go_to_point(c_, home, p_.home_tolerance, power, p_.skills);
  face_ball(p_.face_ball_angle);
  d_.action = a;
}

void Execution::go_to_state(const predictor::TargetState& target, Action a) {
  d_.action = a;
  if (c_.self.stamina < p_.low_stamina) {
    d_.body = skills::go_to_pose(c_, target.pos, target.body, p_.target_tolerance, p_.target_angle_tolerance,
                                 p_.dash_power_tired, p_.skills);
  } else {
    d_.body = predictor::drive_to_state(c_, target);
  }
  face_ball(p_.face_ball_angle);
}

void Execution::formation_position(Situation s) {
  const Side us = ctx_.wm.side();
  const Vec2 ball_own = clamp_to_field(global_to_own(c_.ball.pos, us));
  const Vec2 home = own_to_global(ctx_.formations.get(s).home_position(ctx_.wm.unum(), ball_own), us);
  switch (s) {
    case Situation::Offense: return go_home(home, Action::FormationOffense);
    case Situation::Defense: return go_home(home, Action::FormationDefense);
    case Situation::SetplayOur: return go_home(home, Action::SetplayPosition);
    default: return go_home(home, Action::Formation);
  }
}

void Execution::defend_set_play() {
  if (ctx_.wm.goalie()) return guard_goal();
  const Side us = ctx_.wm.side();
  const Vec2 ball_own = clamp_to_field(global_to_own(c_.ball.pos, us));
  Vec2 home =
      own_to_global(ctx_.formations.get(Situation::SetplayOpp).home_position(ctx_.wm.unum(), ball_own), us);
  const Vec2 off = home - c_.ball.pos;
  // [m] a home on the ball itself keeps its clearance towards our own goal
  constexpr double kOnTheBall = 1e-6;
  const double clearance = ServerParams::kCenterCircleR + p_.setplay_clear_margin;
  if (off.length() < clearance)
    home = c_.ball.pos +
           (off.length() > kOnTheBall ? off : Vec2{-side_sign(us) * 1.0, 0.0}).with_length(clearance);
  home = clamp_to_field(home, -p_.setplay_overhang);
  d_.target = home;
  d_.body = skills::go_to_point(c_, home, p_.home_tolerance);
  face_ball(p_.face_ball_idle_angle);
  d_.action = Action::SetplayDefend;
}

void Execution::guard_goal() {
  const Vec2 p = skills::goalie_position(c_.ball.pos, ctx_.wm.side());
  d_.target = p;
  d_.body = skills::go_to_point(c_, p, p_.goalie_tolerance);
  face_ball(p_.face_ball_goalie_angle);
  d_.action = Action::GoaliePosition;
}

void Execution::approach_restart_ball() {
  const double tol = p_.kicker_approach * c_.type().kickable_area(c_.sp().ball_size);
  d_.body = skills::go_to_point(c_, c_.ball.pos, tol);
  if (!d_.body) d_.body = skills::turn_to_point(c_, c_.ball.pos);
  d_.action = Action::SetplayApproach;
}

void Execution::wait_at_restart_ball() {
  const Vec2 goal = opponent_goal(ctx_.wm.side());
  if (off_body_deg(c_, goal) > p_.face_goal_angle) d_.body = skills::turn_to_point(c_, goal);
  d_.action = Action::SetplayWait;
}

}  // namespace unison
