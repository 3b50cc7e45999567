#pragma once
// What a decision writes: the commands of this cycle and the trace of why (the decision log's
// decision fields, agent/decision-log.md), with the names the log gives them.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/coordination/task.hpp"
#include "unison/geom/vec2.hpp"
#include "unison/model/commands.hpp"
#include "unison/model/play_mode.hpp"

namespace unison {

/// The strategies a player can play (agent/decision/src/strategy.cpp makes them).
enum class Strategy { Default, Solo, Paper };
/// "default" | "solo" | "paper".
std::string_view strategy_name(Strategy s);
/// "paper" | "default" | "solo"; the error names the token.
Expected<Strategy> parse_strategy(std::string_view s);

/// The skill-level action of a decision (decision log `action`; action_name gives the log's string).
enum class Action {
  None,  ///< nothing decided (a replayed record; a set-play kick without any kick skill)
  Idle,
  Frozen,
  Move,
  WaitKickOff,
  SearchBall,
  Catch,
  Tackle,
  Intercept,
  Chase,
  Shoot,
  Pass,
  PassPrepare,
  KickForward,
  Dribble,
  Hold,
  Clear,
  Formation,
  FormationOffense,
  FormationDefense,
  GoaliePosition,
  GetUnstuck,
  Receive,
  Offer,
  Mark,
  Block,
  Wait,
  SetplayApproach,
  SetplayWait,
  SetplayDefend,
  SetplayPosition,
  // The with-ball actions of our set play's kicker ("setplay_" + the action).
  SetplayNone,
  SetplayShoot,
  SetplayPass,
  SetplayKickForward,
  SetplayDribble,
  SetplayHold,
  SetplayClear,
};
/// The decision log's name: "intercept", "setplay_pass", ...; "" for None.
std::string_view action_name(Action a);
/// The set-play kicker's form of a with-ball action (Shoot -> SetplayShoot); others unchanged.
Action as_set_play(Action a);

/// One teammate's part of the team assignment an agent computed (decision log `assignment`).
struct TeamTask {
  Unum unum = 0;
  coordination::Task task = coordination::Task::NoOperation;
  std::optional<Unum> partner{};
  std::optional<double> cost{};  ///< [cycles]
  std::optional<Vec2> target{};  ///< [m, global]
};

/// What to send this cycle and why.
struct Decision {
  std::optional<BodyCommand> body{};
  std::optional<TurnNeck> neck{};
  std::optional<ViewWidth> view{};  ///< change_view when different from the current width
  std::optional<std::string> say{};
  Action action = Action::None;                       ///< what the body command does
  std::optional<Vec2> target{};                       ///< [m, global] where the action goes
  std::optional<Unum> receiver{};                     ///< pass receiver
  std::optional<int> my_reach{};                      ///< [cycles] my intercept cycles (core/sim)
  std::optional<int> mate_reach{};                    ///< [cycles] the fastest teammate's estimated reach
  std::optional<int> opp_reach{};                     ///< [cycles] the fastest opponent's estimated reach
  std::optional<Strategy> strategy{};                 ///< what actually decided (none: a replayed record)
  bool comm = true;                                   ///< false with --comm=off
  std::optional<coordination::Task> task{};           ///< the paper's action (decision-log.md `task`)
  std::optional<Unum> partner{};                      ///< pass2player: receiver; receive_pass: passer
  std::optional<std::vector<TeamTask>> assignment{};  ///< paper only: the whole team assignment
  bool stuck = false;                                 ///< this player believes itself stuck (paper only)
  std::vector<Unum> dead{};                           ///< teammates treated as dead (paper only)
  std::string rule{};  ///< paper only: which claim rule changed the own part (decision-log.md `rule`)
};

/// The paper's task of a Default/Solo skill-level action in play mode `mode`.
coordination::Task task_of_action(Action action, PlayMode mode);

}  // namespace unison
