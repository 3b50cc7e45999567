#pragma once
// Default: the hand-coded team. Set plays (the nearest teammate takes ours, the others take the
// set-play formation), intercept when this player is the fastest teammate to the ball (core/sim
// intercept for itself, the closed-form reach for the others), shoot / pass / dribble / hold /
// clear with the ball, otherwise return to the formation (normal, offense or defense by who
// controls the ball).

#include "unison/decision/strategy.hpp"

namespace unison {

class DefaultStrategy final : public PlayStrategy {
 public:
  [[nodiscard]] Strategy active() const override { return Strategy::Default; }
  void play(const PlayContext& ctx, Decision& d) override;
  void say(const PlayContext& ctx, Decision& d) override;

 private:
  void our_set_play(const PlayContext& ctx, Decision& d);
  void with_ball(const PlayContext& ctx, Decision& d);
};

}  // namespace unison
