#pragma once
// The referee, one rule per class (rcssserver's Referee subclasses, registered in its order:
// time, kick-off, ball stuck/drop ball, offside, free kick, touch (goal + out of field), catch).
// A rule sees the Match after the step's physics and the events the step reported, and acts
// through Match's actions (change_mode, place_ball, award_goal, ...).

#include <optional>
#include <string_view>

#include "unison/base/ids.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/model/state.hpp"

namespace unison::server {

class Match;

class RefereeRule {
 public:
  virtual ~RefereeRule() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Once per step, after the physics.
  virtual void analyse(Match& m) = 0;
  virtual void kick_taken(Match&, const PlayerState&) {}
  virtual void ball_touched(Match&, const PlayerState&) {}
  virtual void ball_caught(Match&, const PlayerState&) {}
  virtual void player_dashed(Match&, const PlayerState&) {}
  virtual void mode_changed(Match&, PlayMode) {}
};

/// TimeRef: half_time after each normal half (then before_kick_off; the other side kicks off),
/// time_up + time_over after nr_normal_halfs*half_time when the score differs or no extra time
/// is configured; extra halves of extra_half_time while drawn ("time_extended"). Penalty
/// shoot-outs are not implemented: a draw after the extra halves ends with time_up.
class TimeRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "time"; }
  void analyse(Match& m) override;

 private:
  Cycle handled_at_ = -1;  ///< the time whose half end was already handled
};

/// auto_mode: kicks off once both teams are complete (11 players), or after connect_wait
/// before-kick-off steps with at least one player per side, plus kick_off_wait steps.
class AutoKickOffRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "auto_kick_off"; }
  void analyse(Match& m) override;
  void mode_changed(Match&, PlayMode) override { ready_steps_ = 0; }

 private:
  int ready_steps_ = 0;
};

/// Goals (TouchRef's goal part): the whole ball behind the goal line between the posts
/// (|x| > 52.5 + ball_size, |y| < goal_width/2) -> goal_<side>_<n>, mode goal_<side> for 50
/// stoppage cycles (ball held), then kick_off of the conceding side with every player in its half.
class GoalRule final : public RefereeRule {
 public:
  static constexpr int kAfterGoalWait = 50;  ///< [cycles] rcssserver AFTER_GOAL_WAIT
  [[nodiscard]] std::string_view name() const override { return "goal"; }
  void analyse(Match& m) override;
};

/// Out of field (TouchRef): ball wholly over the touch line -> kick_in for the side that did not
/// touch it last (drop ball + play_on at the crossing point when nobody touched it); over a goal
/// line outside the goal -> corner_kick when the defenders touched it last, otherwise goal_kick
/// (also when untouched). Ball placement: kick-in on the line at the crossing x, corner at
/// (±(52.5-ckick_margin), ±(34-ckick_margin)), goal kick at (±(52.5-5.5), ±9.16).
class OutOfFieldRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "out_of_field"; }
  void analyse(Match& m) override;
};

/// Set plays (FreeKickRef + the kick-off/kick-in parts): the defending side is kept 9.15 m from
/// the ball (out of the penalty area for goal kicks); the set play is taken by a kick of the
/// favoured side -> play_on (goal kick: once the ball has left the penalty area). Free kick
/// fault: the taker touching the ball again after a dash, before anyone else -> free_kick_fault
/// of its side, 30 cycles, then free_kick for the other side.
class SetPlayRule final : public RefereeRule {
 public:
  static constexpr int kFaultWait = 30;  ///< [cycles] stoppage after a free kick fault
  [[nodiscard]] std::string_view name() const override { return "set_play"; }
  void analyse(Match& m) override;
  void kick_taken(Match& m, const PlayerState& kicker) override;
  void ball_touched(Match& m, const PlayerState& p) override;
  void ball_caught(Match& m, const PlayerState& p) override { ball_touched(m, p); }
  void player_dashed(Match& m, const PlayerState& p) override;
  void mode_changed(Match&, PlayMode) override;

 private:
  std::optional<PlayerId> taker_{};  ///< who took the set play (play_on since)
  bool taker_dashed_ = false;
  bool goal_kick_taken_ = false;
};

/// Drop ball (BallStuckRef + the set-play timeout): a set play not taken within drop_ball_time
/// cycles -> drop_ball then play_on at once, players of both sides cleared 9.15 m from the ball;
/// in play_on a ball that stays within ball_stuck_area [m] for drop_ball_time cycles -> drop ball.
class DropBallRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "drop_ball"; }
  void analyse(Match& m) override;
  void mode_changed(Match&, PlayMode) override { anchor_.reset(); }

 private:
  /// Ball-stuck check in play_on: where the ball was when the watch started, and when.
  std::optional<Vec2> anchor_{};
  Cycle anchor_time_ = 0;
};

/// Stoppages that end by themselves: after offside / back pass / catch fault / free kick fault
/// (30 cycles) the other side gets its (indirect) free kick.
class StoppageRule final : public RefereeRule {
 public:
  static constexpr int kWait = 30;  ///< [cycles]
  [[nodiscard]] std::string_view name() const override { return "stoppage"; }
  void analyse(Match& m) override;
};

}  // namespace unison::server
