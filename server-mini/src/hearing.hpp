#pragma once
// Hearing: what the players hear with their sensors. The says of a cycle (heard at the next
// sensors within audio_cut_dist, by ear, within the hear capacity of rcssserver's
// hear_max/hear_inc/hear_decay), the referee messages of the last step, the trainer's says, and
// the communication faults (mini::comm_drop, mini::comm_breakdown_every/max). Private to
// server-mini.

#include <string>
#include <vector>

#include "unison/base/rng.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/server_io.hpp"

namespace unison::server {

class GameLog;
class PlayerSessions;
struct PlayerSession;

/// (hear T referee MSG): a referee message as players and online coaches hear it.
std::string referee_hear_message(const RefereeEvent& e);

class Hearing {
 public:
  /// `fault_rng` draws the comm faults (the Server restarts it at the kick-off).
  Hearing(const Options& options, Match& match, PlayerSessions& sessions, GameLog& log, Rng& fault_rng,
          ServerStats& stats);

  /// A player's say of this cycle, spoken at `pos`.
  void say(PlayerId from, Vec2 pos, std::string message);
  /// After a step: the says of the cycle become audible at the next sensors (mini::comm_drop
  /// loses each with its probability).
  void end_step();
  /// A referee message of the step, heard with the next sensors.
  void referee_spoke(RefereeEvent e) { referee_.push_back(std::move(e)); }
  /// A trainer (say ...), already quoted, heard by every player with the next sensors.
  void trainer_said(std::string quoted) { trainer_says_.push_back(std::move(quoted)); }

  /// The referee's messages of the last step: (hear T referee MSG).
  void hear_referee(PlayerSession& c) const;
  /// The says of the previous cycle (the capacity refilled by hear_inc first), then the trainer's.
  /// `buf` is a reused message buffer.
  void hear_says(PlayerSession& c, std::string& buf);
  /// After every player's sensors: what was heard is gone.
  void end_sensors();

  /// Player::recoverAll (kick-off of a normal half, a trainer's recover) refills every hear
  /// capacity; `recoveries` is Match::recoveries(): a new value refills.
  void note_recoveries(int recoveries);
  /// Refills the hear capacity of every player.
  void refill_all();

  /// Draws the next communication breakdown when one is due (after a step that advanced time).
  void update_faults();
  [[nodiscard]] const std::vector<Breakdown>& breakdowns() const { return breakdowns_; }

 private:
  struct Say {
    PlayerId from;
    Vec2 pos;
    std::string message;
  };
  [[nodiscard]] bool in_breakdown() const;
  [[nodiscard]] double cycles_per_second() const;

  const Options& options_;
  Match& match_;
  PlayerSessions& sessions_;
  GameLog& log_;
  Rng& fault_rng_;
  ServerStats& stats_;
  std::vector<Say> says_;                  ///< says of the current cycle (heard at the next sensors)
  std::vector<Say> says_to_deliver_;       ///< says of the previous cycle, heard at this sensors
  std::vector<RefereeEvent> referee_;      ///< referee messages of the last step
  std::vector<std::string> trainer_says_;  ///< trainer (say ...) heard by players at the next sensors
  int recoveries_seen_ = 0;                ///< Match::recoveries() whose hear-capacity refill is done
  std::vector<Breakdown> breakdowns_;
  Cycle next_breakdown_ = 0;
};

}  // namespace unison::server
