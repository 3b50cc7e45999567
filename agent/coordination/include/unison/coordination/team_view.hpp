#pragma once
// A team view: the world as one robot believes it (paper section 2: "the robot constructs a model
// of the environment from each other robot's local view by primarily relying on the key features
// of that robot"). The assignment (team_assignment.hpp) is a pure function of a TeamView, so that every
// agent given the same view computes the same assignment.
//
// Frame: rcssserver's global frame (m, m/cycle). Teammates are kept sorted by uniform number;
// dead teammates are left out.

#include <array>
#include <optional>
#include <vector>

#include "unison/base/ids.hpp"
#include "unison/coordination/task.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/model/state.hpp"
#include "unison/predictor/features.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison::coordination {

/// A teammate's said intent (its key feature, say_codec's SayIntent) as a listener holds it:
/// evidence of what it is doing, used as such in every view (coordinator.hpp: claims on the ball,
/// the pass partner). Only fresh ones (age <= ViewParams::claim_max_age) are kept.
struct Claim {
  int age = 0;                    ///< [cycles] 0 = said in the previous cycle (heard now)
  bool handling = false;          ///< it executes a ball-handling task
  double cost = 0.0;              ///< [cycles] its own predicted cost then (0: at / with the ball)
  std::optional<Unum> pass_to{};  ///< it passes to this teammate
  bool handoff = false;           ///< pass_to is a handoff: the ball it sent is that teammate's (TeamSay)
};

/// Where a teammate stands with rcssserver's free-kick rule after it took our restart kick
/// (FreeKickRef: once the restart kick put the ball in play, the kicker may kick it again only as
/// part of the same compound kick, i.e. before it dashes; touching it after a dash and before any
/// other player touched it is a free_kick_fault, the opponents' free kick).
enum class RestartKick {
  None,      ///< not the restart kicker (or another player touched the ball since)
  Compound,  ///< the kicker, the ball still at its foot: it may kick it again, not go to it
  Done,      ///< the kicker, the ball left it: no ball handling until another player touches it
};

struct Mate {
  Unum unum = 0;
  bool goalie = false;
  predictor::MotionState state{};  ///< [m, m/cycle, global]
  int type_id = 0;
  double sigma = 0.0;                 ///< [m] 1-sigma position uncertainty in this view
  bool known = true;                  ///< false: never observed (state is a guess; placed at its home)
  bool stuck = false;                 ///< believes / announced itself stuck (only get_unstuck is feasible)
  bool frozen = false;                ///< after a tackle (rcssserver tackle_cycles): no action is feasible
  Task previous = Task::NoOperation;  ///< the task it executed last cycle (stability bonus)
  std::optional<Unum> previous_partner{};
  std::optional<Claim> claim{};  ///< what it said it does (fresh only; the viewer: what it said itself)
  RestartKick restart = RestartKick::None;  ///< it took our restart kick (free_kick_fault rule)
  int handling_for = 0;  ///< [cycles] in a row up to last cycle it handled the ball in the viewer's team
                         ///  assignments (its own part or the simulated one)
};

struct Opponent {
  Vec2 pos{};
  Vec2 vel{};
  bool goalie = false;
};

struct TeamView {
  Unum viewer = 0;         ///< whose view this is
  Side side = Side::Left;  ///< our side
  PlayMode mode = PlayMode::PlayOn;
  Cycle time = 0;
  int setplay_elapsed = 0;  ///< [cycles] since the current play mode began
  bool ball_known = false;
  BallState ball{};            ///< [m, m/cycle]
  double ball_sigma = 100.0;   ///< [m]
  std::vector<Mate> mates;     ///< alive teammates (the viewer included), sorted by unum
  std::vector<Opponent> opps;  ///< opponents believed (tracks of the other side)
  bool claims_on = false;      ///< teammates' said intents are heard (communication on and
                               ///  `hearing`): the coordinator resolves ball conflicts by them
                               ///  (coordinator.hpp)
  int silent_yields = 0;       ///< [cycles] in a row the viewer yielded the ball to a teammate that
                               ///  goes in the simulation but has not said so (coordinator.hpp)
  bool hearing = false;        ///< communication on and a teammate was heard lately
                               ///  (ViewParams::hearing_window): what this agent says is heard
                               ///  too (a breakdown silences both ways), so a pass receiver
                               ///  learns the receiver from the passer's say (best_pass)

  [[nodiscard]] const Mate* mate(Unum u) const;
  [[nodiscard]] int index_of(Unum u) const;  ///< -1 when not in the view
};

/// What the coordinator knows beyond the world model (kept across cycles).
struct ViewMemory {
  std::array<Task, kMaxPlayers + 1> previous{};  ///< last cycle's team assignment
  std::array<std::optional<Unum>, kMaxPlayers + 1> previous_partner{};
  std::array<std::optional<Vec2>, kMaxPlayers + 1> previous_target{};  ///< [m] where each was going
  std::array<int, kMaxPlayers + 1> handling_for{};                     ///< Mate::handling_for
  std::array<bool, kMaxPlayers + 1> dead{};                            ///< left out of the assignment
  std::array<bool, kMaxPlayers + 1> stuck{};                           ///< announced (say) or own detection
  std::array<std::optional<Claim>, kMaxPlayers + 1> claim{};  ///< fresh said intents (the own: last said)
  int setplay_elapsed = 0;
  Unum restart_kicker = 0;    ///< took our last restart kick, nobody else touched the ball since (0: none)
  bool restart_left = false;  ///< ... and the ball has left its kickable area since (RestartKick::Done)
};

struct ViewParams {
  int mate_max_age = 60;                  ///< [cycles] older teammate tracks count as not observed
  double mate_sigma_growth = 0.3;         ///< [m/cycle] uncertainty added per cycle of a track's age
  int heard_ball_max_age = 10;            ///< [cycles] a teammate's said ball older than this is ignored
  double heard_ball_sigma_growth = 0.25;  ///< [m/cycle] said-ball uncertainty added per cycle of age
  int opp_max_age = 30;                   ///< [cycles] older opponent tracks are left out
  double task_speed = 0.6;                ///< [m/cycle] a teammate not seen lately is believed to have moved
                                          ///  this fast towards the target of its task (dead reckoning by
                                          ///  the team assignment: "all sequences of chosen actions are
                                          ///  locally known")
  double home_speed = 0.5;                ///< [m/cycle] the same for gohome / set_play
  int claim_max_age = 1;                  ///< [cycles] said intents older than this are not used (the
                                          ///  ball handler speaks 2 cycles of 3: speaks_now)
  int hearing_window = 12;                ///< [cycles] a view is `hearing` while some teammate was heard
                                          ///  this recently (a handler far up the pitch misses two or
                                          ///  three round-robin speakers in a row; see
                                          ///  docs/coordination-notes.md)
};

/// The viewer's own view, from its world model.
TeamView build_own_view(const WorldModel& wm, const ViewMemory& mem, const ViewParams& p = {});
/// Teammate j's view as the owner of `own` imagines it (mental simulation): the owner's view with
/// j as viewer, and the ball j said last (advanced to now with the free-ball model, its
/// uncertainty growing with age) when that is more certain than the owner's own ball; without
/// j's key features (communication failed / off) the owner's own estimate is used.
TeamView build_teammate_view(const TeamView& own, const WorldModel& wm, Unum j, bool use_heard,
                             const ViewParams& p = {});

}  // namespace unison::coordination
