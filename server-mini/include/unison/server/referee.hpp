#pragma once
// The referee, one rule per class (rcssserver's Referee subclasses, registered in its order:
// time, kick-off, ball stuck/drop ball, offside, stoppages, free kick, touch (goal + out of
// field), catch, foul, penalty shoot-out). A rule sees the Match after the step's physics and the
// events the step reported, and acts through Match's actions (change_mode, place_ball, ...).
//
// Frame: rcssserver's global frame (x to the right goal, y down), metres; side_sign(Left) = +1
// as rcssserver's LEFT = 1.

#include <optional>
#include <set>
#include <string_view>
#include <vector>

#include "unison/base/ids.hpp"
#include "unison/base/rng.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/model/state.hpp"

namespace unison::server {

class Match;

/// The play modes of a penalty shoot-out (rcssserver Referee::isPenaltyShootOut).
constexpr bool is_penalty_mode(PlayMode m) {
  return m >= PlayMode::PenaltySetupLeft && m <= PlayMode::PenaltyScoreRight;
}

class RefereeRule {
 public:
  virtual ~RefereeRule() = default;
  [[nodiscard]] virtual std::string_view name() const = 0;
  /// Once per step, after the physics.
  virtual void analyse(Match& m) = 0;
  /// A kick or tackle pushed the ball with |accel| = accel_r [m/cycle^2].
  virtual void kick_taken(Match&, const PlayerState&, double /*accel_r*/) {}
  /// A kick/tackle in a mode that allows kicks did not reach the ball.
  virtual void kick_failed(Match&, const PlayerState&) {}
  /// A tackle moved the ball with |accel| = accel_r (rcssserver Referee::tackleTaken: every
  /// referee but the foul and penalty ones takes it as a kick). `foul`: the (tackle A true) flag
  /// was given while an opponent had the ball kickable.
  virtual void tackle_taken(Match& m, const PlayerState& tackler, double accel_r, bool /*foul*/) {
    kick_taken(m, tackler, accel_r);
  }
  /// Touched without a kick (collision; also called first for a catch and a punch).
  virtual void ball_touched(Match&, const PlayerState&) {}
  virtual void ball_caught(Match&, const PlayerState&) {}
  virtual void ball_punched(Match&, const PlayerState&) {}
  virtual void player_dashed(Match&, const PlayerState&) {}
  virtual void mode_changed(Match&, PlayMode) {}
};

/// rcssserver's stoppage timing: the call resets a counter, every following analyse increments
/// it, the players of the offending side are cleared from the ball once it exceeds
/// kWait - kClearTime, and it ends when it exceeds kWait (so a call made by a command at T,0 ends
/// at T,31; one made by a collision during a step at T,0 ends at T+1,30).
struct StoppageTiming {
  static constexpr int kWait = 30;      ///< [cycles] AFTER_OFFSIDE_WAIT, AFTER_BACKPASS_WAIT, ...
  static constexpr int kClearTime = 5;  ///< [cycles] CLEAR_PLAYER_TIME
};

/// TimeRef: half_time after each normal half (before_kick_off, the other side kicks off);
/// at the end of normal time: time_up_without_a_team when a side never connected and extra time
/// is configured, time_up when the score differs (or, with golden_goal, as soon as it differs
/// in extra time), time_extended for each extra half while drawn; after the last extra half
/// time_up, unless penalty_shoot_outs and still drawn (then PenaltyRule takes over).
class TimeRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "time"; }
  void analyse(Match& m) override;

 private:
  int halves_done_ = 0;  ///< rcssserver's s_half_time_count
};

/// auto_mode kick-off (Stadium::checkAutoMode): while before_kick_off, with 22 players or after
/// the first half a kick_off_wait countdown runs, otherwise a connect_wait countdown; the
/// kick-off comes when either reaches 0 (so after connect_wait steps even with a team missing).
class AutoKickOffRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "auto_kick_off"; }
  void analyse(Match& m) override;

 private:
  std::optional<int> kick_off_wait_{};
  std::optional<int> connect_wait_{};
};

/// Goals (TouchRef's goal part): the whole ball behind the goal line between the posts
/// (|x| > 52.5 + ball_size, |y| < goal_width/2) -> goal_<side>_<n>, mode goal_<side>; 51
/// stoppage steps later (++count > AFTER_GOAL_WAIT) kick_off of the conceding side with every
/// player in its half.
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
/// fault: the taker kicking or touching the ball again after a dash, before anyone else ->
/// free_kick_fault of its side (ball kept where it is, out of the side's penalty area); the
/// stoppage itself is StoppageRule's.
class SetPlayRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "set_play"; }
  void analyse(Match& m) override;
  void kick_taken(Match& m, const PlayerState& kicker, double accel_r) override;
  void ball_touched(Match& m, const PlayerState& p) override;
  void player_dashed(Match& m, const PlayerState& p) override;
  void mode_changed(Match&, PlayMode) override;

 private:
  void call_fault(Match& m, Side side);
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

/// OffsideRef (use_offside). At every kick (or touch) in play_on and the free kicks, the
/// kicker's teammates beyond the offside line - the farther of the opponents' second-last
/// player (counted from the half-way line: opponents in their attacking half do not count) and
/// the ball - become candidates; a candidate that next touches or kicks the ball, or tries a
/// kick within offside_active_area_size of it, is offside -> offside_<kicker side>, the ball at
/// (offside line, candidate y) (moved out of the goal area / inside the corner-kick margins).
/// Two kicks in one cycle cancel the mark; kick-ins, corners and goal kicks set none. During the
/// 30 stoppage cycles the offending side is kept 2.5 m off the ball and behind the offside line
/// minus offside_kick_margin, the last 5 also 9.15 m off the ball; then free_kick of the other
/// side. Before and at the kick-off, forbid_kick_off_offside puts players back into their half
/// (before kick-off at a random point of it, drawn from the match Rng).
class OffsideRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "offside"; }
  void analyse(Match& m) override;
  void kick_taken(Match& m, const PlayerState& kicker, double accel_r) override {
    set_mark(m, kicker, accel_r);
  }
  void kick_failed(Match& m, const PlayerState& kicker) override;
  void ball_touched(Match& m, const PlayerState& p) override { set_mark(m, p, 0.0); }
  void mode_changed(Match&, PlayMode pm) override {
    if (pm != PlayMode::PlayOn) candidates_.clear();
  }

  /// The current offside candidates and their offside positions (for tests and logs).
  struct Candidate {
    PlayerId id;
    Vec2 pos;  ///< (offside line, player y)
  };
  [[nodiscard]] const std::vector<Candidate>& candidates() const { return candidates_; }

 private:
  void set_mark(Match& m, const PlayerState& kicker, double accel_r);
  void call_offside(Match& m);
  void keep_players_back(Match& m);

  std::vector<Candidate> candidates_;
  Vec2 offside_pos_{};
  Cycle last_kick_time_ = -1;
  int last_kick_stoppage_ = -1;
  double last_kick_accel_ = 0.0;
  Side last_kicker_side_ = Side::Neutral;
  int after_offside_ = 0;
};

/// The stoppages after a back pass, a catch fault and a free kick fault (CatchRef's and
/// FreeKickRef's halves, with StoppageTiming): the offending side's players are cleared from the
/// ball in the last 5 cycles (5.5 m for a back pass, defenders may stay on the goal line; else
/// 9.15 m), then indirect_free_kick (back pass) or free_kick for the other side.
class StoppageRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "stoppage"; }
  void analyse(Match& m) override;
  void mode_changed(Match&, PlayMode pm) override;

 private:
  int count_ = 0;
};

/// CatchRef. A legal catch (ball at least partly in the goalie's penalty area) gives the goalie's
/// side a free kick with the goalie holding the ball (goalie_max_moves moves allowed, see
/// core/sim apply_move); a catch (or a punch) with the ball outside the area, or a goalie carrying
/// the ball out of it, is a catch_fault (ball moved out of the area, 30 cycles, free_kick for the
/// other side). back_passes: a catch of a ball last kicked by a teammate (not undone by an
/// opponent's touch; not the goalie's own kick after an opponent's, not a kick and catch in the
/// same cycle) is a back_pass (ball moved out of the goal area, 30 cycles, indirect_free_kick).
class CatchRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "catch"; }
  void analyse(Match& m) override;
  void kick_taken(Match& m, const PlayerState& kicker, double accel_r) override;
  void ball_touched(Match& m, const PlayerState& p) override;
  void ball_caught(Match& m, const PlayerState& goalie) override;
  void ball_punched(Match& m, const PlayerState& goalie) override;
  void mode_changed(Match&, PlayMode pm) override;

 private:
  bool back_pass(const Match& m, const PlayerState& goalie, bool punched) const;
  void clear_passers() {
    last_passer_.reset();
    before_last_passer_.reset();
  }
  bool left_touched_ = false;  ///< per step: did each side touch the ball
  bool right_touched_ = false;
  std::optional<PlayerId> last_passer_{};
  std::optional<PlayerId> before_last_passer_{};
  Cycle last_passer_time_ = -1;
};

/// FoulRef (v14 fouls). At every tackle that moves the ball, outside a penalty shoot-out, each
/// enabled opponent of the tackler with the ball in its kickable area is judged
/// (Referee::checkFoul), drawing from the match Rng:
/// * an intentional foul (the tackle's foul flag): the opponent is charged (frozen foul_cycles,
///   "(foul (charged N))") and the foul is seen with the tackler type's foul_detect_probability;
/// * "from behind": the opponent dashed this or the previous cycle, stands between the tackler
///   and the ball (no farther than the ball, in front along the tackler-ball line, within the
///   two player sizes of it) and faces away (body within 90 deg of the tackler-ball direction).
///   Then a seen intentional foul is a yellow card (red with red_card_probability), and an
///   unintentional tackle is a foul with foul_detect_probability (and a yellow card with
///   red_card_probability, as rcssserver draws it).
/// A foul (callFoul): the ball at the tackler's position (on the pitch, out of both goal areas and
/// out of the fouled side's penalty area), foul_charge_<tackler side>, the tackler's foul count,
/// then the card (yellow_card_l_6, a second yellow adds red_card_l_6; the red-carded player is
/// discarded: Match::red_card). 30 stoppage cycles follow (the fouling side kept 9.15 m, 5.5 m in
/// its penalty area, from the ball in the last 5), then free_kick for the other side, or
/// indirect_free_kick when the ball lies in the fouling side's penalty area. foul_push_<side>
/// (only set by a trainer) runs the same stoppage.
class FoulRule final : public RefereeRule {
 public:
  static constexpr int kAfterFoulWait = 30;  ///< [cycles] rcssserver AFTER_FOUL_WAIT
  [[nodiscard]] std::string_view name() const override { return "foul"; }
  void analyse(Match& m) override;
  void tackle_taken(Match& m, const PlayerState& tackler, double accel_r, bool foul) override;
  void mode_changed(Match&, PlayMode pm) override;

 private:
  void call_foul(Match& m, const PlayerState& tackler);
  int after_foul_ = 0;  ///< stoppage cycles since the call
};

/// What the referee saw in one tackle (Referee::checkFoul's three flags).
struct TackleFoul {
  bool charge = false;
  bool yellow = false;
  bool red = false;
  [[nodiscard]] bool any() const { return charge || yellow || red; }
};
/// Referee::checkFoul, used by FoulRule and, in a shoot-out, PenaltyRule (see FoulRule): judges
/// a ball-moving tackle by `tackler`, drawing from the match Rng, and charges (freezes) the
/// opponents an intentional foul hits.
TackleFoul judge_tackle_foul(Match& m, const PlayerState& tackler, bool foul);

/// PenaltyRef (penalty_shoot_outs): when normal and extra time end drawn, a coin toss (match Rng)
/// picks the goal ("penalty_onfield_l/r") and the side that starts; each kick runs
/// penalty_setup (pen_setup_wait: the taker within 2 m of the ball on the spot pen_dist_x from the
/// goal, its teammates in the centre circle, its goalie off the pitch; the other goalie on the goal
/// line within pen_max_goalie_dist_x), penalty_ready (pen_ready_wait), penalty_taken
/// (pen_taken_wait) and penalty_score/penalty_miss (pen_before_setup_wait), sides alternating.
/// With pen_coach_moves_players the referee puts wrongly placed players right, otherwise a wrong
/// placement at the end of a phase is a penalty_foul. A second kick (unless pen_allow_mult_kicks),
/// a kick by another player or a defending field player, a kick in setup, or a catch outside the
/// area are fouls (scored for / missed by the taker). After pen_nr_kicks each the first uneven
/// round ends it (penalty_winner_l/r); after pen_max_extra_kicks more, penalty_draw (or a random
/// winner with pen_random_winner); a side that can no longer catch up loses at once. Then
/// time_over.
class PenaltyRule final : public RefereeRule {
 public:
  [[nodiscard]] std::string_view name() const override { return "penalty"; }
  void analyse(Match& m) override;
  void kick_taken(Match& m, const PlayerState& kicker, double accel_r) override;
  /// PenaltyRef::tackleTaken: in the setup, ready and taken phases a tackle judged a foul
  /// (judge_tackle_foul) is a penalty_foul of the tackler's side; otherwise it is a kick.
  void tackle_taken(Match& m, const PlayerState& tackler, double accel_r, bool intentional) override;
  void ball_caught(Match& m, const PlayerState& goalie) override;
  void ball_punched(Match& m, const PlayerState& goalie) override { ball_caught(m, goalie); }
  void mode_changed(Match& m, PlayMode pm) override;

  [[nodiscard]] Side goal_side() const { return pen_side_; }
  [[nodiscard]] Side taker_side() const { return taker_side_; }
  [[nodiscard]] int kicks_taken() const { return nr_taken_; }

 private:
  void start(Match& m);
  void next_kick(Match& m);
  void score(Match& m, Side side);
  void miss(Match& m, Side side);
  void foul(Match& m, Side side);
  void check_result(Match& m);
  bool players_ok(const Match& m, Side side) const;
  void place_players(Match& m, Side side);
  void freeze_ball(Match& m);
  [[nodiscard]] std::optional<PlayerId> candidate_taker(const Match& m) const;

  bool started_ = false;
  bool over_ = false;             ///< decided: the next analyse ends the match
  Side pen_side_ = Side::Left;    ///< the goal the kicks go at
  Side taker_side_ = Side::Left;  ///< the side taking the current kick
  int timer_ = -1;
  int nr_taken_ = 0;
  std::optional<PlayerId> last_taker_{};
  std::set<Unum> taken_l_, taken_r_;
  Vec2 prev_ball_{};
};

}  // namespace unison::server
