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

#include <optional>
#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/formation/formation.hpp"
#include "unison/model/commands.hpp"
#include "unison/skills/skills.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

enum class Strategy { Default, Solo };
std::string_view strategy_name(Strategy s);
/// "default" | "solo"; the error names the token.
Expected<Strategy> parse_strategy(std::string_view s);

/// What to send this cycle and why.
struct Decision {
  std::optional<BodyCommand> body{};
  std::optional<TurnNeck> neck{};
  std::optional<ViewWidth> view{};   ///< change_view when different from the current width
  std::optional<std::string> say{};
  std::string action;                ///< e.g. "intercept", "pass", "move", "formation"
  std::optional<Vec2> target{};      ///< [m, global] where the action goes
  std::optional<Unum> receiver{};    ///< pass receiver
  std::optional<int> my_reach{};     ///< [cycles] my intercept cycles (core/sim)
  std::optional<int> mate_reach{};   ///< [cycles] the fastest teammate's estimated reach
  std::optional<int> opp_reach{};    ///< [cycles] the fastest opponent's estimated reach
};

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
  double opp_control_margin = 2.0;  ///< [cycles] a side controls the ball when its reach is this much better
  double say_ball_dist = 20.0;      ///< [m] say the ball only when it was seen this cycle closer than this
  int say_position_period = 4;      ///< [cycles] otherwise say the own position this often
};

class Brain {
 public:
  Brain(const FormationSet& formations, Strategy strategy, DecisionParams params = {})
      : formations_(formations), strategy_(strategy), params_(params) {}

  /// This cycle's decision. Never throws; with an unknown world it scans.
  Decision decide(const WorldModel& wm);

  [[nodiscard]] Strategy strategy() const { return strategy_; }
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

  const FormationSet& formations_;
  Strategy strategy_;
  DecisionParams params_;
  PlayMode last_mode_ = PlayMode::Null;
  Cycle mode_start_ = 0;
};

}  // namespace unison
