#pragma once
// A strategy: how a player plays the ball and positions itself while the game runs, and what it
// says. The Brain (brain.hpp) does what every strategy shares (time over, frozen after a tackle,
// before kick-off, neck and view, the task of an action) and asks its strategy for the rest.
// A new strategy is one file (a class deriving from PlayStrategy) and one row in strategy.cpp.

#include <memory>
#include <optional>

#include "unison/coordination/coordinator.hpp"
#include "unison/decision/decision.hpp"
#include "unison/decision/decision_params.hpp"
#include "unison/formation/formation.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

/// What a strategy reads each cycle (all borrowed for the call).
struct PlayContext {
  const WorldModel& wm;
  const FormationSet& formations;
  const DecisionParams& params;
  Cycle mode_start = 0;  ///< the cycle the current play mode began
  bool comm = true;      ///< false with --comm=off: teammates neither hear us nor are heard
};

class PlayStrategy {
 public:
  virtual ~PlayStrategy() = default;
  /// The strategy that decides this cycle (Decision::strategy): Paper without a coordinator
  /// plays Default.
  [[nodiscard]] virtual Strategy active() const = 0;
  /// The game runs (not time over or a move mode) and this player is not frozen: writes d.body
  /// and the trace (action, target, receiver, reaches). A strategy that knows the paper's task
  /// writes d.task and d.partner (and the assignment); else the Brain derives them from the action.
  virtual void play(const PlayContext& ctx, Decision& d) = 0;
  /// Frozen after a tackle: the server ignores body commands, the Brain sets Action::Frozen after
  /// this. Default: nothing.
  virtual void play_frozen(const PlayContext& /*ctx*/, Decision& /*d*/) {}
  /// With comm on, after body, neck and view are chosen (every cycle, whatever was played): d.say.
  virtual void say(const PlayContext& ctx, Decision& d) = 0;
  /// After the commands were sent (the paper's stuck detection needs the command).
  virtual void note_sent(const WorldModel& /*wm*/, const std::optional<BodyCommand>& /*body*/) {}
};

/// The strategy `s`; the coordinator is the Paper strategy's (without one it plays Default), the
/// others drop it.
std::unique_ptr<PlayStrategy> make_strategy(Strategy s,
                                            std::unique_ptr<coordination::Coordinator> coordinator);

}  // namespace unison
