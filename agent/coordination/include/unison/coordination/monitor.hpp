#pragma once
// Section 3.1 of the paper: stuck robots (Δ) and dead teammates; section 2: minimal
// communication (who speaks when).
//
//  * StuckDetector: "Recording the low level commands ξ sent to the robot we can predict the
//    robot's changes in state. If they differ significantly from the measured changes in state we
//    assume the robot is not able to move correctly." Each cycle Δ predicts the velocity after the
//    command sent last cycle from the previous estimate; sense_body measures it (the body sensor's
//    speed, the most precise motion measurement a player has). Several consecutive cycles in
//    which a commanded motion is not seen => stuck; a few cycles of motion as predicted => free.
//  * DeadDetector: "a robot ... will be detected (if not moving and not communicating for a
//    certain time) ... Moving again it will be considered alive again." Counted in play-on
//    cycles only (everybody stands still in stoppages).
//  * speaks_now(): the speaking schedule under rcssserver's hear capacity (hear_max 1,
//    hear_inc 1, hear_decay 1: a player hears one teammate per cycle, the others are lost).

#include <array>
#include <optional>
#include <vector>

#include "unison/base/ids.hpp"
#include "unison/model/commands.hpp"
#include "unison/model/state.hpp"
#include "unison/predictor/dynamics.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison::coordination {

struct StuckParams {
  double min_predicted_speed = 0.12;  ///< [m/cycle] only commanded motion at least this fast counts
  double max_ratio = 0.45;  ///< observed speed along the prediction below this share of it = not moving
  int cycles_to_stuck = 6;  ///< consecutive bad cycles => stuck
  int cycles_to_free = 3;   ///< consecutive good cycles => free again
};

class StuckDetector {
 public:
  explicit StuckDetector(StuckParams p = {}) : p_(p) {}
  /// One cycle: `before` the previous cycle's estimate (with its effort), `cmd` the body command
  /// sent then, `observed` this cycle's estimate. Returns the stuck belief after this cycle.
  bool update(const predictor::Dynamics& delta, const predictor::MotionState& before, double effort,
              const std::optional<BodyCommand>& cmd, const predictor::MotionState& observed,
              const PlayerType& type);
  /// The same with the Δ prediction already made (tests).
  bool update_predicted(const predictor::MotionState& predicted, const predictor::MotionState& before,
                        const predictor::MotionState& observed);
  [[nodiscard]] bool stuck() const { return stuck_; }
  [[nodiscard]] int bad_cycles() const { return bad_; }
  void reset() {
    stuck_ = false;
    bad_ = good_ = 0;
  }

 private:
  StuckParams p_;
  bool stuck_ = false;
  int bad_ = 0, good_ = 0;
};

struct DeadParams {
  int silent_cycles = 100;  ///< [play-on cycles] without moving or talking => dead
  double move_dist = 1.0;   ///< [m] a sighted displacement this large counts as moving
};

class DeadDetector {
 public:
  explicit DeadDetector(DeadParams p = {}) : p_(p) {}
  /// Once per cycle. `use_heard` false (--comm=off): talking is not evidence.
  void update(const WorldModel& wm, bool use_heard);
  /// Direct evidence (tests / replay): at play-on cycle count `now`.
  void observe_seen(Unum u, const Vec2& pos, long now);
  void observe_heard(Unum u, long now);
  void tick() { ++now_; }
  [[nodiscard]] bool dead(Unum u) const;
  [[nodiscard]] std::vector<Unum> dead_list() const;
  [[nodiscard]] long now() const { return now_; }

 private:
  struct Track {
    long alive = 0;                ///< last play-on cycle with evidence of life (moved or talked)
    long seen = -1;                ///< last play-on cycle it was sighted
    std::optional<Vec2> anchor{};  ///< sighted position since which it has not moved
  };
  DeadParams p_;
  long now_ = 0;
  std::array<Track, kMaxPlayers + 1> t_{};
  std::array<Cycle, kMaxPlayers + 1> heard_time_{};
};

/// The speaking schedule: two cycles of three (time % 3 != 0) belong to the teammate handling the
/// ball (its key features and its claim matter most for who goes to the ball), the third goes
/// round-robin over the uniform numbers, so that at most one teammate (two when beliefs about the
/// ball handler differ) speaks per cycle. Without a ball handler (`ball_handled` false: the
/// opponents' set plays and stoppages) every cycle goes round-robin (time % 11), so that when their
/// kick starts play every view has heard each teammate's position within the last 11 cycles
/// instead of 33.
/// A newcomer on the ball waits for a handler slot (docs/coordination-notes.md: speaking schedule).
bool speaks_now(Cycle time, Unum me, bool i_handle_ball, bool ball_handled = true);
/// The cycles that belong to the ball handler (time % 3 != 0). The period trades hearing each
/// teammate often against hearing the handler often (docs/coordination-notes.md: speaking schedule).
bool handler_slot(Cycle time);

/// The ball a kicker tells its teammates in the cycle of its kick (the say is heard next cycle and
/// the listener moves the said ball one free step: world_model / build_teammate_view): the
/// position now and the velocity the kick gives it (rcssserver: the kick's acceleration, capped at
/// ball_accel_max, is added to the velocity before the step), so that the listeners learn of the
/// kick one cycle after it instead of when they next see the ball. `leaves`: the ball is out of
/// the kicker's kickable area after the step (the kick plays it away: a shot's or a clearance's
/// claim ends; the first kick of a two-kick plan keeps it).
struct KickedBall {
  BallState said{};     ///< [m, m/cycle] position now, velocity right after the kick
  bool leaves = false;  ///< not kickable by the kicker next cycle (its own motion included)
};
std::optional<KickedBall> ball_after_own_kick(const PlayerState& self, const BallState& ball,
                                              const Kick& kick, const PlayerType& type,
                                              const ServerParams& sp);
/// The same for a tackle, as if it succeeds (nullopt when it would not move the ball).
std::optional<KickedBall> ball_after_own_tackle(const PlayerState& self, const BallState& ball,
                                                const Tackle& tackle, const PlayerType& type,
                                                const ServerParams& sp);

}  // namespace unison::coordination
