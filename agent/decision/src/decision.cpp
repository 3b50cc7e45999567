#include "unison/decision/decision.hpp"

#include <array>
#include <utility>

namespace unison {
namespace {

using coordination::Task;

struct ActionRow {
  Action action;
  std::string_view name;
  Task task;  ///< the paper's task in play_on (task_of_action)
};

// Every action, its decision-log name and its paper task in play_on.
constexpr std::array<ActionRow, 38> kActions{{
    {Action::None, "", Task::GoHome},
    {Action::Idle, "idle", Task::GoHome},
    {Action::Frozen, "frozen", Task::GoHome},
    {Action::Move, "move", Task::SetPlay},
    {Action::WaitKickOff, "wait_kick_off", Task::SetPlay},
    {Action::SearchBall, "search_ball", Task::GoHome},
    {Action::Catch, "catch", Task::Goalie},
    {Action::Tackle, "tackle", Task::Block},
    {Action::Intercept, "intercept", Task::Go2Ball},
    {Action::Chase, "chase", Task::Go2Ball},
    {Action::Shoot, "shoot", Task::Shoot2Goal},
    {Action::Pass, "pass", Task::Pass2Player},
    {Action::PassPrepare, "pass_prepare", Task::GoHome},
    {Action::KickForward, "kick_forward", Task::ClearBall},
    {Action::Dribble, "dribble", Task::Dribble},
    {Action::Hold, "hold", Task::Dribble},
    {Action::Clear, "clear", Task::ClearBall},
    {Action::Formation, "formation", Task::GoHome},
    {Action::FormationOffense, "formation_offense", Task::GoHome},
    {Action::FormationDefense, "formation_defense", Task::GoHome},
    {Action::GoaliePosition, "goalie_position", Task::Goalie},
    {Action::GetUnstuck, "get_unstuck", Task::GoHome},
    {Action::Receive, "receive", Task::GoHome},
    {Action::Offer, "offer", Task::GoHome},
    {Action::Mark, "mark", Task::GoHome},
    {Action::Block, "block", Task::GoHome},
    {Action::Wait, "wait", Task::GoHome},
    // Set-play actions are set_play whatever the mode.
    {Action::SetplayApproach, "setplay_approach", Task::SetPlay},
    {Action::SetplayWait, "setplay_wait", Task::SetPlay},
    {Action::SetplayDefend, "setplay_defend", Task::SetPlay},
    {Action::SetplayPosition, "setplay_position", Task::SetPlay},
    {Action::SetplayNone, "setplay_", Task::SetPlay},
    {Action::SetplayShoot, "setplay_shoot", Task::SetPlay},
    {Action::SetplayPass, "setplay_pass", Task::SetPlay},
    {Action::SetplayKickForward, "setplay_kick_forward", Task::SetPlay},
    {Action::SetplayDribble, "setplay_dribble", Task::SetPlay},
    {Action::SetplayHold, "setplay_hold", Task::SetPlay},
    {Action::SetplayClear, "setplay_clear", Task::SetPlay},
}};

const ActionRow& row_of(Action a) {
  for (const auto& r : kActions)
    if (r.action == a) return r;
  return kActions.front();
}

}  // namespace

std::string_view action_name(Action a) { return row_of(a).name; }

Action as_set_play(Action a) {
  switch (a) {
    case Action::None: return Action::SetplayNone;
    case Action::Shoot: return Action::SetplayShoot;
    case Action::Pass: return Action::SetplayPass;
    case Action::KickForward: return Action::SetplayKickForward;
    case Action::Dribble: return Action::SetplayDribble;
    case Action::Hold: return Action::SetplayHold;
    case Action::Clear: return Action::SetplayClear;
    default: return a;
  }
}

Task task_of_action(Action action, PlayMode mode) {
  const Task t = row_of(action).task;
  // Any non-play-on positioning or restart is set_play (decision-log.md).
  if (mode != PlayMode::PlayOn && t != Task::Goalie) return Task::SetPlay;
  return t;
}

}  // namespace unison
