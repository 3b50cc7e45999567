#pragma once
// The one place where a decided action becomes skill calls, for every strategy: each call writes
// Decision::body and Decision::action (and the target, receiver or reach the action has), and
// the ones that may fail return whether their skill applied (false: the decision is unchanged).

#include <optional>
#include <vector>

#include "unison/decision/strategy.hpp"
#include "unison/formation/formation.hpp"
#include "unison/predictor/features.hpp"
#include "unison/skills/skills.hpp"

namespace unison {

class Execution {
 public:
  Execution(const PlayContext& ctx, Decision& d);
  [[nodiscard]] const skills::SkillContext& skill() const { return c_; }
  /// The ball is within this player's kickable area.
  [[nodiscard]] bool kickable() const;

  // --- with the ball
  bool shoot(const std::optional<Vec2>& goalie);  ///< target: skills::shoot_target
  /// shoot() when the opponent goal centre is closer than shoot_dist.
  bool shoot_in_range(const std::optional<Vec2>& goalie);
  bool pass(const Vec2& to, std::optional<Unum> receiver);
  bool kick_forward(const Vec2& to);
  bool dribble(const Vec2& to);
  bool hold(const std::optional<Vec2>& threat);
  bool clear();

  // --- without it
  bool tackle();  ///< towards the opponent goal, when it surely works
  /// The goalie's catch of a ball in its penalty area, seen at most `max_ball_age` cycles ago.
  bool catch_ball(std::optional<int> max_ball_age);
  /// plan_intercept: reach, first command and meeting point; with `face_ball`, a turn to the
  /// ball when the plan has no command (kickable now).
  bool intercept(bool face_ball);
  /// go_to_point towards `point` at chase_tolerance.
  void chase(const Vec2& point);
  void search_ball();
  /// What the hand-coded strategies do first: without a ball, search it; in the opponents'
  /// kick-off or set play, defend_set_play. True when that decided.
  bool search_or_defend_set_play();

  // --- positioning
  /// To `home` at a power by distance and stamina, then facing the ball.
  void go_home(const Vec2& home, Action a);
  /// To a target state with the go-to-state driver P was trained on (go_to_pose when tired).
  void go_to_state(const predictor::TargetState& target, Action a);
  /// The formation home of situation `s` for the ball's position.
  void formation_position(Situation s);
  /// Their set play: the set-play formation, kCenterCircleR + setplay_clear_margin from the ball (the goalie guards).
  void defend_set_play();
  /// The goalie's guard position on the line from the goal centre to the ball.
  void guard_goal();
  /// Our set play's kicker: to the ball (no target written).
  void approach_restart_ball();
  /// Our set play's kicker at the ball: facing the opponent goal.
  void wait_at_restart_ball();
  /// Without a body command yet: turn to the ball when the body is more than `max_deg` off.
  void face_ball(double max_deg);

 private:
  bool kick(const std::optional<skills::KickPlan>& k, Action a);

  const PlayContext& ctx_;
  const DecisionParams& p_;
  Decision& d_;
  skills::SkillContext c_;
};

}  // namespace unison

namespace unison {

/// The opponents a player with the ball takes into account: every track not of its own side
/// (unknown sides included) seen at most `max_age` cycles ago, and the (last such) opponent goalie.
struct OpponentsSeen {
  std::vector<Vec2> positions;  ///< [m, global]
  std::optional<Vec2> goalie;   ///< [m, global]
};
OpponentsSeen opponents_seen(const WorldModel& wm, int max_age);

/// A teammate a pass may go to: seen at most teammate_max_age cycles ago, pass_min..pass_max
/// [m] from the ball.
struct PassCandidate {
  const PlayerEstimate* mate;
  double dist;  ///< [m] from the ball
};
std::vector<PassCandidate> pass_candidates(const WorldModel& wm, const Vec2& ball, const DecisionParams& dp);

}  // namespace unison
