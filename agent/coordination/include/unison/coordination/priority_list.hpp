#pragma once
// The priority lists (paper eq. 4): the actions of each phase in priority order, one slot per
// action instance, with the fixed target states of the positioning actions.

#include <optional>
#include <vector>

#include "unison/coordination/coord_params.hpp"
#include "unison/coordination/cost_model.hpp"
#include "unison/coordination/team_view.hpp"
#include "unison/formation/formation.hpp"

namespace unison::coordination {

/// One instance of an action in the priority list.
struct Slot {
  Task task = Task::NoOperation;
  int index = 0;                                   ///< which offer point / marked opponent
  std::optional<predictor::TargetState> target{};  ///< fixed target state (offer/block/mark)
};

/// Offense: get_unstuck (one per stuck mate), shoot2goal, pass2player, dribble, clear_ball,
///   go2ball, receive_pass, offer4pass x offer_count, gohome x N, goalie.
/// Defense: get_unstuck..., go2ball, block, mark x mark_count, gohome x N, goalie.
/// Our set play: get_unstuck..., go2ball (the kicker), offer4pass x offer_count, gohome x N, goalie;
///   once the kicker holds the ball and waited setplay_wait cycles, the offense list.
/// Opponent set play: get_unstuck..., set_play x N, goalie.
std::vector<Slot> priority_list(const TeamView& v, Phase phase, const CostModel& m, const CoordParams& p);
/// The formation home of a mate for the phase (global); in their set play, off the ball's circle.
Vec2 home_of(const TeamView& v, const Mate& r, Phase phase, const FormationSet& f, const CoordParams& p);

}  // namespace unison::coordination
