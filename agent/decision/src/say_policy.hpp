#pragma once
// What a player says (the say message of agent/worldmodel's say codec), and when: a listener
// hears one teammate a cycle (hear_max 1), so who speaks matters as much as what is said.

#include <optional>
#include <string>

#include "unison/coordination/coordinator.hpp"
#include "unison/decision/decision.hpp"
#include "unison/decision/decision_params.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

/// Default and Solo: the ball by the player that believes it is the closest teammate to it and
/// sees it well this cycle, else its position alone on its round-robin turn; nothing unlocalized.
std::optional<std::string> closest_ball_say(const WorldModel& wm, const DecisionParams& p);

/// This cycle's own part of the paper's team assignment, as the say policy reads it.
struct OwnPart {
  std::optional<coordination::Task> task{};
  std::optional<Unum> partner{};
  std::optional<double> cost{};       ///< [cycles] said with the claim
  std::optional<double> challenge{};  ///< [cycles] this cycle's challenge on the ball (said)
  std::optional<Unum> release_to{};   ///< the handoff of a ball it can no longer reach (said)
  bool mate_holds = false;            ///< a teammate holds the ball in the team assignment (its kick may be
                                      ///  said now: the round-robin speaker stays silent)
};

/// Paper: the key features (own position, the ball when seen this or last cycle, the stuck flag)
/// and the intent (SayIntent: handling the ball at which cost, the pass receiver) on the speaking
/// schedule (coordination::speaks_now); kicks, passes, challenges and handoffs at once.
class PaperSay {
 public:
  /// d.say from `own` and this cycle's body command; tells `coord` what was said.
  void say(const WorldModel& wm, const DecisionParams& p, coordination::Coordinator& coord,
           const OwnPart& own, Decision& d);
  /// The receiver said last cycle in a ball handler's slot (coordination::handler_slot: no other
  /// teammate spoke), so the pass may be kicked now.
  [[nodiscard]] const std::optional<Unum>& pass_announced() const { return pass_announced_; }

 private:
  void stay_silent(coordination::Coordinator& coord, Cycle now);
  std::optional<Unum> pass_announced_{};
};

}  // namespace unison
