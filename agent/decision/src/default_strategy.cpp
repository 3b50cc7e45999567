#include "default_strategy.hpp"

#include <algorithm>

#include "execution.hpp"
#include "say_policy.hpp"
#include "unison/coordination/pitch_rules.hpp"
#include "unison/decision/situation.hpp"
#include "unison/model/pitch.hpp"
#include "unison/sim/closed_form.hpp"

namespace unison {
namespace {

const PlayerType& type_of_player(const WorldModel& wm, const PlayerEstimate& p) {
  const auto& types = wm.player_types();
  if (p.side == wm.side() && p.unum) {
    const auto t = static_cast<std::size_t>(wm.type_of(*p.unum));
    if (t < types.size()) return types[t];
  }
  return types.front();
}

/// Fastest estimated reach of a team's tracked players (teammates: side == ours).
struct Reach {
  std::optional<int> cycles;
  std::optional<Unum> unum;
};
Reach best_reach(const WorldModel& wm, bool ours, const DecisionParams& dp) {
  Reach r;
  const Side want = ours ? wm.side() : opposite(wm.side());
  for (const auto& p : wm.players()) {
    if (p.side != want || p.age > dp.track_max_age) continue;
    const auto n = skills::estimate_reach_cycles(type_of_player(wm, p), wm.server_params(), p.pos,
                                                 wm.ball().state, dp.reach_horizon, dp.reach_extra_cycles);
    if (!n) continue;
    const bool better =
        !r.cycles || *n < *r.cycles || (*n == *r.cycles && p.unum && r.unum && *p.unum < *r.unum);
    if (better) r = Reach{n, p.unum};
  }
  return r;
}

/// Side a gets to the ball `margin` cycles before side b (a side without a reach never does).
bool first_by(const std::optional<int>& a, const std::optional<int>& b, double margin) {
  return a && (!b || *a + margin < *b);
}

double own_x(const WorldModel& wm, const Vec2& global) { return global_to_own(global, wm.side()).x; }

}  // namespace

void DefaultStrategy::play(const PlayContext& ctx, Decision& d) {
  const WorldModel& wm = ctx.wm;
  const DecisionParams& dp = ctx.params;
  Execution x(ctx, d);
  const skills::SkillContext& c = x.skill();
  if (x.search_or_defend_set_play()) return;
  const PlayMode mode = wm.play_mode();
  const Side us = wm.side();
  if (is_kick_off_of(mode, us) || is_set_play_of(mode, us)) return our_set_play(ctx, d);
  if (wm.goalie() && x.catch_ball(dp.catch_ball_max_age)) return;
  if (x.kickable()) return with_ball(ctx, d);

  // Who gets there first: the same closed-form estimate for me and for everyone I track, so
  // that every teammate computing this reaches the same answer from equal beliefs.
  const auto mine = skills::estimate_reach_cycles(c.type(), c.sp(), c.self.pos, c.ball, dp.reach_horizon,
                                                  dp.reach_extra_cycles);
  const Reach mate = best_reach(wm, true, dp);
  const Reach opp = best_reach(wm, false, dp);
  d.mate_reach = mate.cycles;
  d.opp_reach = opp.cycles;
  // Tackle an opponent who has the ball when it surely works.
  if (opp.cycles && *opp.cycles == 0 && x.tackle()) return;
  const int margin = dp.intercept_margin;
  bool chase = mine && (!mate.cycles || *mine < *mate.cycles + margin ||
                        (*mine == *mate.cycles + margin && (!mate.unum || wm.unum() < *mate.unum)));
  if (wm.goalie() && chase) {
    // The goalie leaves its goal only for balls it meets inside its own penalty area.
    const Vec2 meet = sim::ball_position_after(c.ball, *mine, c.sp().ball_decay);
    chase = Pitch::penalty_area(us).contains(meet);
  }
  if (chase) {
    if (!x.intercept(false)) x.chase(c.ball.pos + c.ball.vel);
    return;
  }
  if (wm.goalie()) return x.guard_goal();
  std::optional<int> ours = mine;
  if (mate.cycles && (!ours || *mate.cycles < *ours)) ours = mate.cycles;
  Situation s = Situation::Normal;
  if (first_by(opp.cycles, ours, dp.opp_control_margin)) s = Situation::Defense;
  if (first_by(ours, opp.cycles, dp.opp_control_margin)) s = Situation::Offense;
  x.formation_position(s);
}

void DefaultStrategy::our_set_play(const PlayContext& ctx, Decision& d) {
  const WorldModel& wm = ctx.wm;
  Execution x(ctx, d);
  const skills::SkillContext& c = x.skill();
  const Side us = wm.side();
  // The kicker: the goalie for goal kicks and balls it holds, else the nearest teammate
  // (ties to the lower number).
  bool me = true;
  if (coordination::goalie_restart(wm.play_mode(), us, c.ball.pos)) {
    me = wm.goalie();
  } else {
    const double my_d = c.self.pos.dist(c.ball.pos);
    for (const auto& p : wm.players()) {
      if (p.side != us || p.age > ctx.params.track_max_age) continue;
      const double pd = p.pos.dist(c.ball.pos);
      if (pd < my_d || (pd == my_d && p.unum && *p.unum < wm.unum())) me = false;
    }
  }
  if (!me) return x.formation_position(Situation::SetplayOur);
  if (!x.kickable()) {
    x.approach_restart_ball();
    d.target = c.ball.pos;
    return;
  }
  if (wm.time() - ctx.mode_start < ctx.params.setplay_wait) return x.wait_at_restart_ball();
  with_ball(ctx, d);
  d.action = as_set_play(d.action);
}

void DefaultStrategy::with_ball(const PlayContext& ctx, Decision& d) {
  const WorldModel& wm = ctx.wm;
  const DecisionParams& dp = ctx.params;
  Execution x(ctx, d);
  const skills::SkillContext& c = x.skill();
  const Side us = wm.side();
  const Vec2 goal = opponent_goal(us);
  const OpponentsSeen opps = opponents_seen(wm, dp.opponent_max_age);
  if (x.shoot_in_range(opps.goalie)) return;
  // Pass targets: teammates seen lately, in range, with an open lane; the farthest forward.
  const coordination::LaneShape shape{dp.lane_width, dp.lane_growth, dp.lane_beyond};
  std::optional<std::pair<double, const PlayerEstimate*>> best;
  for (const auto& [mate, dist] : pass_candidates(wm, c.ball.pos, dp)) {
    const coordination::PassLane lane(c.ball.pos, mate->pos, shape);
    if (std::any_of(opps.positions.begin(), opps.positions.end(),
                    [&](const Vec2& o) { return lane.blocked_by(o); }))
      continue;
    const double score = own_x(wm, mate->pos) - dp.pass_length_weight * dist;
    if (!best || score > best->first) best = {score, mate};
  }
  const Angle forward = (goal - c.self.pos).dir();
  std::optional<double> nearest_opp;
  bool cone_free = true;
  for (const Vec2& o : opps.positions) {
    const double dd = o.dist(c.self.pos);
    if (!nearest_opp || dd < *nearest_opp) nearest_opp = dd;
    if (dd < dp.dribble_space && std::fabs(((o - c.self.pos).dir() - forward).deg()) < dp.dribble_cone)
      cone_free = false;
  }
  const double me_x = own_x(wm, c.self.pos);
  const bool set_play = is_set_play_of(wm.play_mode(), us) || is_kick_off_of(wm.play_mode(), us);
  if (cone_free && !set_play) {
    Vec2 t = global_to_own(c.self.pos, us) + Vec2{dp.dribble_step, 0.0};
    t.y = std::clamp(t.y * dp.dribble_y_shrink, -dp.dribble_y_max, dp.dribble_y_max);
    t = own_to_global(clamp_to_field(t, dp.dribble_field_margin), us);
    if (x.dribble(t)) return;
  }
  if (best && best->first > me_x - dp.pass_back_max && x.pass(best->second->pos, best->second->unum)) return;
  if ((me_x < dp.clear_x || set_play) && x.clear()) return;
  if (nearest_opp && *nearest_opp < dp.hold_threat_dist) {
    std::optional<Vec2> threat;
    for (const Vec2& o : opps.positions)
      if (o.dist(c.self.pos) == *nearest_opp) threat = o;
    if (x.hold(threat)) return;
  }
  if (x.dribble(goal)) return;
  x.hold(std::nullopt);
}

void DefaultStrategy::say(const PlayContext& ctx, Decision& d) {
  d.say = closest_ball_say(ctx.wm, ctx.params);
}

}  // namespace unison
