#pragma once
// The player's decision: from its world model to this cycle's commands, with a trace of why.
// Sees only `const WorldModel&` (no text, sockets or files); the app serializes the commands and
// writes the trace into the decision log.
//
// The Brain does what every strategy shares: time over, frozen after a tackle, the before-kick-off
// (move) from the before-kick-off formation, neck and view, and the paper's task of a skill-level
// action (Decision::task, so that the statistics compare the strategies on the same terms). The
// rest is its strategy's (strategy.hpp; one class per file in src/):
//  * Default (default_strategy): set plays, intercept when this player is the fastest teammate,
//    shoot / pass / dribble / hold / clear with the ball, else the formation by who controls it.
//  * Solo (solo_strategy): every player decides only from its own view by plain distance (the
//    ablation baseline, team name "Solo").
//  * Paper (paper_strategy; the default of unison-player): the coordination of Buck, Schmitt and
//    Beetz (agent/coordination): the whole team's assignment by the prioritized greedy algorithm
//    with the neural projector P as cost, its own task executed with the skills. Needs a
//    Coordinator (make_coordinator loads P and Δ); without one it plays Default.
// The skill calls of every strategy go through one place (src/execution), what a player says
// through its say policy (src/say_policy).

#include <memory>
#include <optional>
#include <string>

#include "unison/base/expected.hpp"
#include "unison/coordination/coordinator.hpp"
#include "unison/decision/decision.hpp"
#include "unison/decision/decision_params.hpp"
#include "unison/decision/strategy.hpp"
#include "unison/formation/formation.hpp"
#include "unison/model/commands.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

/// Loads P (projector.nn) and Δ (dynamics.nn) from `models_dir` and makes the paper's
/// coordinator. Errors name the file. Δ is optional: without dynamics.nn, stuck detection is off.
Expected<std::unique_ptr<coordination::Coordinator>> make_coordinator(const FormationSet& formations,
                                                                      const std::string& models_dir,
                                                                      coordination::CoordParams params = {});

class Brain {
 public:
  /// The coordinator is the Paper strategy's (the others do not use it).
  Brain(const FormationSet& formations, Strategy strategy, DecisionParams params = {},
        std::unique_ptr<coordination::Coordinator> coordinator = nullptr);
  /// Without a coordinator the Paper strategy cannot run: it falls back to Default. Call before
  /// the first decision (the strategy is made anew).
  void set_coordinator(std::unique_ptr<coordination::Coordinator> c);
  /// --comm=off: never say (the caller also drops heard teammate messages).
  void set_comm(bool on) { comm_ = on; }
  [[nodiscard]] bool comm() const { return comm_; }
  /// After the commands were sent (the paper's stuck detection needs the command).
  void note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body);

  /// This cycle's decision. Never throws; with an unknown world it scans.
  Decision decide(const WorldModel& wm);

  [[nodiscard]] Strategy strategy() const { return kind_; }
  [[nodiscard]] bool paper_active() const { return strategy_->active() == Strategy::Paper; }
  [[nodiscard]] const DecisionParams& params() const { return params_; }

 private:
  void before_kick_off(const WorldModel& wm, Decision& d) const;
  void neck_and_view(const WorldModel& wm, Decision& d) const;
  [[nodiscard]] bool kick_soon(const WorldModel& wm) const;

  const FormationSet& formations_;
  Strategy kind_;
  DecisionParams params_;
  std::unique_ptr<PlayStrategy> strategy_;
  bool comm_ = true;
  PlayMode last_mode_ = PlayMode::Null;
  Cycle mode_start_ = 0;
};

}  // namespace unison
