#include "solo_strategy.hpp"

#include <algorithm>

#include "execution.hpp"
#include "say_policy.hpp"
#include "unison/decision/situation.hpp"
#include "unison/model/pitch.hpp"

namespace unison {

void SoloStrategy::play(const PlayContext& ctx, Decision& d) {
  const WorldModel& wm = ctx.wm;
  Execution x(ctx, d);
  const skills::SkillContext& c = x.skill();
  if (x.search_or_defend_set_play()) return;
  const PlayMode mode = wm.play_mode();
  const Side us = wm.side();
  if (wm.goalie() && mode == PlayMode::PlayOn && x.catch_ball(std::nullopt)) return;
  if (x.kickable()) return with_ball(ctx, d);
  if (closest_teammate_to(wm, c.ball.pos, ctx.params.track_max_age) &&
      (!wm.goalie() || Pitch::penalty_area(us).contains(c.ball.pos))) {
    if (!x.intercept(false)) {
      x.chase(c.ball.pos);
      d.target = c.ball.pos;
    }
    d.action = Action::Chase;
    return;
  }
  if (wm.goalie()) return x.guard_goal();
  x.formation_position(Situation::Normal);
}

void SoloStrategy::with_ball(const PlayContext& ctx, Decision& d) {
  Execution x(ctx, d);
  const OpponentsSeen opps = opponents_seen(ctx.wm, ctx.params.opponent_max_age);
  if (x.shoot_in_range(opps.goalie)) return;
  // The nearest teammate in pass range, nothing else.
  const auto candidates = pass_candidates(ctx.wm, x.skill().ball.pos, ctx.params);
  const auto nearest_mate =
      std::min_element(candidates.begin(), candidates.end(),
                       [](const PassCandidate& a, const PassCandidate& b) { return a.dist < b.dist; });
  const PlayerEstimate* nearest = nearest_mate == candidates.end() ? nullptr : nearest_mate->mate;
  if (nearest && x.pass(nearest->pos, nearest->unum)) return;
  // Else forward: at the goal's shot target when near it, else at the goal centre.
  const Side us = ctx.wm.side();
  const Vec2 goal = opponent_goal(us);
  const bool near_goal = x.skill().self.pos.dist(goal) < ctx.params.kick_forward_aim_dist;
  if (x.kick_forward(near_goal ? skills::shoot_target(x.skill().sp(), us, opps.goalie) : goal)) return;
  x.hold(std::nullopt);
}

void SoloStrategy::say(const PlayContext& ctx, Decision& d) { d.say = closest_ball_say(ctx.wm, ctx.params); }

}  // namespace unison
