#pragma once
// Solo: every player decides only from its own view by plain distance: it chases the ball when it
// believes it is the closest of its team, passes to the nearest teammate it sees, and otherwise
// goes to its normal-formation home. Team name "Solo", the ablation baseline.

#include "unison/decision/strategy.hpp"

namespace unison {

class SoloStrategy final : public PlayStrategy {
 public:
  [[nodiscard]] Strategy active() const override { return Strategy::Solo; }
  void play(const PlayContext& ctx, Decision& d) override;
  void say(const PlayContext& ctx, Decision& d) override;

 private:
  void with_ball(const PlayContext& ctx, Decision& d);
};

}  // namespace unison
