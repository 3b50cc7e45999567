#pragma once
// Soccer rules of thumb both the coordination (agent/coordination's team view) and the decision
// layer apply to the pitch: who takes a restart, and which opponents block a pass. One definition,
// parameterized where the callers tune it differently.

#include "unison/base/ids.hpp"
#include "unison/geom/vec2.hpp"
#include "unison/model/play_mode.hpp"

namespace unison::coordination {

/// [m] A free kick of a side in its own penalty area this close to its goal line is its goalie's
/// (the free kick after the goalie caught the ball).
inline constexpr double kGoalieFreeKickDepth = 6.0;

/// The goalie of `side` takes this restart: `side`'s goal kick, or its free kick with the ball
/// [m, global] in its penalty area within kGoalieFreeKickDepth of its goal line.
bool goalie_restart(PlayMode mode, Side side, Vec2 ball);

/// How wide a pass lane is: an opponent blocks it when it is closer to the line than
/// width + growth * (its distance along the line), from the passer up to `beyond` past the receiver.
struct LaneShape {
  double width = 0.0;   ///< [m] at the passer
  double growth = 0.0;  ///< [m/m] added per metre along the line
  double beyond = 0.0;  ///< [m] the lane goes on this far past the receiver
};

/// The lane of a pass from `from` to `to` (distinct points) [m, any one frame].
class PassLane {
 public:
  PassLane(Vec2 from, Vec2 to, LaneShape shape);
  /// An opponent at `opp` blocks the lane.
  [[nodiscard]] bool blocked_by(Vec2 opp) const;
  /// [m] the pass length.
  [[nodiscard]] double length() const { return length_; }

 private:
  Vec2 from_;
  double length_;
  Vec2 dir_;  ///< unit vector from `from` to `to`
  LaneShape shape_;
};

}  // namespace unison::coordination
