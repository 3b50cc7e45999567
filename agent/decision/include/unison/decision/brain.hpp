#pragma once
// The player's decision: from its world model to this cycle's commands, with a trace of why.
// Sees only `const WorldModel&` (no text, sockets or files); the app serializes the commands and
// writes the trace into the decision log.
//
// Strategies:
//  * Default: kick-off positioning with (move) from the before-kick-off formation, set plays
//    (the nearest teammate takes them, the others take the set-play formation), intercept when
//    this player is the fastest teammate to the ball (core/sim intercept for itself, the
//    closed-form reach for the others), shoot / pass / dribble / hold / clear with the ball,
//    otherwise return to the formation (normal, offense or defense by who controls the ball).
//  * Solo: every player decides only from its own view by plain distance: it chases the ball
//    when it believes it is the closest of its team, passes to the nearest teammate it sees,
//    and otherwise goes to its normal-formation home. Team name "Solo", the ablation baseline.
//  * Paper (the default of unison-player): the coordination of Buck, Schmitt and Beetz
//    (agent/coordination): every cycle the agent computes the whole team's assignment of the
//    paper's actions by the prioritized greedy algorithm with the neural projector P as cost,
//    simulates each teammate's view to know its choice, and executes its own task with the
//    skills (paper.cpp). Needs a Coordinator (make_coordinator loads P and Δ).
// Every strategy also reports the paper's task name of what it does (Decision::task), so that the
// statistics compare the strategies on the same terms.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/coordination/coordinator.hpp"
#include "unison/formation/formation.hpp"
#include "unison/model/commands.hpp"
#include "unison/skills/skills.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

enum class Strategy { Default, Solo, Paper };
std::string_view strategy_name(Strategy s);
/// "paper" | "default" | "solo"; the error names the token.
Expected<Strategy> parse_strategy(std::string_view s);

/// One teammate's part of the team assignment an agent computed (decision log `assignment`).
struct TeamTask {
  Unum unum = 0;
  std::string task;  ///< coordination::task_name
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
  std::string action;                                 ///< e.g. "intercept", "pass", "move", "formation"
  std::optional<Vec2> target{};                       ///< [m, global] where the action goes
  std::optional<Unum> receiver{};                     ///< pass receiver
  std::optional<int> my_reach{};                      ///< [cycles] my intercept cycles (core/sim)
  std::optional<int> mate_reach{};                    ///< [cycles] the fastest teammate's estimated reach
  std::optional<int> opp_reach{};                     ///< [cycles] the fastest opponent's estimated reach
  std::string strategy;                               ///< "paper" | "default" | "solo": what actually decided
  bool comm = true;                                   ///< false with --comm=off
  std::string task;                                   ///< the paper's action name (decision-log.md `task`)
  std::optional<Unum> partner{};                      ///< pass2player: receiver; receive_pass: passer
  std::optional<std::vector<TeamTask>> assignment{};  ///< paper only: the whole team assignment
  bool stuck = false;                                 ///< this player believes itself stuck (paper only)
  std::vector<Unum> dead{};                           ///< teammates treated as dead (paper only)
  std::string rule{};  ///< paper only: which claim rule changed the own part (decision-log.md `rule`)
};

/// The paper's task name for a Default/Solo skill-level action in play mode `mode`.
std::string task_of_action(std::string_view action, PlayMode mode);

/// Loads P (projector.nn) and Δ (dynamics.nn) from `models_dir` and makes the paper's
/// coordinator. Errors name the file. Δ is optional: without dynamics.nn, stuck detection is off.
Expected<std::unique_ptr<coordination::Coordinator>> make_coordinator(const FormationSet& formations,
                                                                      const std::string& models_dir,
                                                                      coordination::CoordParams params = {});

struct DecisionParams {
  skills::SkillParams skills{};
  double shoot_dist = 20.0;         ///< [m] shoot when the opponent goal centre is closer than this
  double dribble_space = 6.0;       ///< [m] dribble when no opponent is this close in the forward cone
  double dribble_cone = 50.0;       ///< [deg] half-angle of that cone
  double pass_min = 4.0;            ///< [m] shortest pass
  double pass_max = 35.0;           ///< [m] longest pass
  double lane_width = 2.5;          ///< [m] an opponent this close to the pass line blocks it (+0.1 per m)
  int teammate_max_age = 12;        ///< [cycles] teammates seen longer ago are not pass targets
  int intercept_margin = 0;         ///< [cycles] chase when my reach <= best teammate's reach + margin
  double home_tolerance = 1.5;      ///< [m] close enough to the formation home
  double move_tolerance = 0.6;      ///< [m] before kick-off: (move) again when farther from home
  double setplay_clearance = 9.65;  ///< [m] keep this far from the ball in opponent set plays (9.15 + margin)
  int setplay_wait = 15;            ///< [cycles] our set-play kicker waits this long for the others
  double low_stamina = 3500.0;      ///< [stamina] below this, return to formation at reduced power
  double pass_commit_free = 2.0;    ///< [m] paper: a passer with no opponent this close holds the ball
                                    ///  one cycle and says its receiver before the kick (the receiver
                                    ///  decides receive_pass in the kick cycle). An unsaid pass matched
                                    ///  ~53%, a said one 99%: 3 m (kicking at once with an opponent at
                                    ///  2-3 m) gave pass-match 81.2%, 2 m 89.9% (48 games each), one on
                                    ///  the ball 98.69 / 98.64%, paired -0.05 +- 0.11 (within noise)
  double opp_control_margin = 2.0;  ///< [cycles] a side controls the ball when its reach is this much better
  double say_ball_dist = 20.0;      ///< [m] say the ball only when it was seen this cycle closer than this
                                    ///  (and this player believes it is the closest teammate to it)
};

class Brain {
 public:
  Brain(const FormationSet& formations, Strategy strategy, DecisionParams params = {},
        std::unique_ptr<coordination::Coordinator> coordinator = nullptr)
      : formations_(formations), strategy_(strategy), params_(params), coord_(std::move(coordinator)) {}
  /// Without a coordinator the Paper strategy cannot run: it falls back to Default.
  void set_coordinator(std::unique_ptr<coordination::Coordinator> c) { coord_ = std::move(c); }
  /// --comm=off: never say (the caller also drops heard teammate messages).
  void set_comm(bool on) { comm_ = on; }
  [[nodiscard]] bool comm() const { return comm_; }
  /// After the commands were sent (the paper's stuck detection needs the command).
  void note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body);

  /// This cycle's decision. Never throws; with an unknown world it scans.
  Decision decide(const WorldModel& wm);

  [[nodiscard]] Strategy strategy() const { return strategy_; }
  [[nodiscard]] bool paper_active() const { return strategy_ == Strategy::Paper && coord_ != nullptr; }
  [[nodiscard]] const DecisionParams& params() const { return params_; }

 private:
  void play_default(const WorldModel& wm, Decision& d);
  void play_solo(const WorldModel& wm, Decision& d);
  void before_kick_off(const WorldModel& wm, Decision& d);
  void with_ball(const WorldModel& wm, Decision& d, bool solo);
  void our_set_play(const WorldModel& wm, Decision& d, bool solo);
  void opp_set_play(const WorldModel& wm, Decision& d);
  void formation_position(const WorldModel& wm, Decision& d, Situation s);
  void goalie_play(const WorldModel& wm, Decision& d);
  void neck_and_view(const WorldModel& wm, Decision& d);
  // Paper strategy (paper.cpp).
  void play_paper(const WorldModel& wm, Decision& d);
  void execute_task(const WorldModel& wm, const coordination::TeamDecision& td, Decision& d);
  void paper_say(const WorldModel& wm, Decision& d);

  const FormationSet& formations_;
  Strategy strategy_;
  DecisionParams params_;
  std::unique_ptr<coordination::Coordinator> coord_;
  bool comm_ = true;
  std::optional<coordination::Task> paper_task_{};       ///< this cycle's own task (for the say schedule)
  std::optional<coordination::Task> paper_prev_task_{};  ///< last cycle's own task (pass commitment)
  std::optional<Unum> paper_partner_{};                  ///< this cycle's own partner (said with pass2player)
  std::optional<Unum> paper_prev_partner_{};             ///< last cycle's own partner (pass commitment)
  std::optional<Unum> pass_announced_{};     ///< the receiver said last cycle in a ball handler's slot
                                             ///  (coordination::handler_slot: no other teammate spoke)
  std::optional<double> paper_cost_{};       ///< [cycles] this cycle's own cost (said with the claim)
  std::optional<double> paper_challenge_{};  ///< [cycles] this cycle's challenge on the ball (said)
  std::optional<Unum> paper_release_to_{};   ///< this cycle's handoff of a ball it can no longer reach (said)
  bool paper_mate_holds_ = false;  ///< a teammate holds the ball in this cycle's team assignment (its
                                   ///  kick may be said now: the round-robin speaker stays silent)
  PlayMode last_mode_ = PlayMode::Null;
  Cycle mode_start_ = 0;
};

}  // namespace unison
