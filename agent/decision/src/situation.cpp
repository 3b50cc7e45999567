#include "unison/decision/situation.hpp"

namespace unison {

bool is_set_play_of(PlayMode m, Side side) {
  for (PlayMode left : {PlayMode::KickInLeft, PlayMode::FreeKickLeft, PlayMode::CornerKickLeft,
                        PlayMode::GoalKickLeft, PlayMode::IndFreeKickLeft})
    if (m == sided(left, side)) return true;
  // A fault of one side gives the other side the free kick (rcssserver: offside_l -> free_kick_r).
  for (PlayMode left : {PlayMode::OffsideLeft, PlayMode::BackPassLeft, PlayMode::FreeKickFaultLeft,
                        PlayMode::CatchFaultLeft, PlayMode::FoulChargeLeft, PlayMode::FoulPushLeft})
    if (m == sided(left, opposite(side))) return true;
  return false;
}

bool is_kick_off_of(PlayMode m, Side side) { return m == sided(PlayMode::KickOffLeft, side); }

bool is_move_mode(PlayMode m) {
  return m == PlayMode::BeforeKickOff || m == PlayMode::AfterGoalLeft || m == PlayMode::AfterGoalRight;
}

bool closest_teammate_to(const WorldModel& wm, const Vec2& point, int max_age) {
  const double my_d = wm.self().state.pos.dist(point);
  for (const auto& p : wm.players())
    if (p.side == wm.side() && p.age <= max_age && p.pos.dist(point) < my_d) return false;
  return true;
}

skills::SkillContext skill_context(const WorldModel& wm) {
  skills::SkillContext c{wm.sim_params(), wm.self().state, wm.ball().state, wm.play_mode()};
  if (static_cast<std::size_t>(c.self.type_id) >= wm.player_types().size()) c.self.type_id = 0;
  c.self.id = PlayerId{wm.side(), wm.unum()};
  c.self.goalie = wm.goalie();
  c.ball.accel = {};
  return c;
}

}  // namespace unison
