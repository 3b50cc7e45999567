#pragma once
// Paper: the coordination of Buck, Schmitt and Beetz (agent/coordination). Every cycle the agent
// computes the whole team's assignment of the paper's actions by the prioritized greedy algorithm
// with the neural projector P as cost, simulates each teammate's view to know its choice, and
// executes its own task with the skills: go2ball by plan_intercept; receive_pass, offer4pass,
// block and mark by the go-to-state driver P was trained on; the ball actions by kick skills.
// Without a coordinator it plays Default.

#include <memory>

#include "default_strategy.hpp"
#include "say_policy.hpp"
#include "unison/decision/strategy.hpp"

namespace unison {

class PaperStrategy final : public PlayStrategy {
 public:
  explicit PaperStrategy(std::unique_ptr<coordination::Coordinator> coordinator)
      : coord_(std::move(coordinator)) {}
  [[nodiscard]] Strategy active() const override { return coord_ ? Strategy::Paper : Strategy::Default; }
  void play(const PlayContext& ctx, Decision& d) override;
  /// The coordinator still runs (its team assignment leaves this player out: no_operation).
  void play_frozen(const PlayContext& ctx, Decision& d) override;
  void say(const PlayContext& ctx, Decision& d) override;
  void note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body) override;

 private:
  void execute_task(const PlayContext& ctx, const coordination::TeamDecision& td, Decision& d);

  std::unique_ptr<coordination::Coordinator> coord_;
  DefaultStrategy fallback_;
  PaperSay say_;
  OwnPart own_{};                                  ///< this cycle's own part (for the say schedule)
  std::optional<coordination::Task> prev_task_{};  ///< last cycle's own task (pass commitment)
  std::optional<Unum> prev_partner_{};             ///< last cycle's own partner (pass commitment)
};

}  // namespace unison
