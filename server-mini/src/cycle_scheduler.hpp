#pragma once
// The cycle scheduler: reads every socket (the init port, players, coaches, monitors, trainer),
// sends the per-cycle sensors with rcssserver's see timing, and steps the match in synch mode
// (sensors + (think), wait for every (done), step) or in real time (simulator_step ms per
// cycle). Private to server-mini.
//
// Per cycle a player receives, in this order (SPEC §0.1): the replies to its datagrams (sent at
// once), the referee's hear from the step, sense_body, fullstate (if on), player hear, see (every
// 1/2/3 steps for narrow/normal/wide in synch_see mode), and (think) in synch mode.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "unison/base/clock.hpp"
#include "unison/base/expected.hpp"
#include "unison/base/rng.hpp"
#include "unison/net/transport.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/sensors.hpp"
#include "unison/server/server_io.hpp"

namespace unison::server {

class CommandExecutor;
class GameLog;
class Handshake;
class Hearing;
class MatchControl;
class MonitorPort;
class OnlineCoachPort;
class PlayerSessions;
class TrainerPort;
struct PlayerSession;

/// The parts the scheduler reads from and sends to.
struct ScheduledParts {
  Handshake& handshake;
  PlayerSessions& sessions;
  CommandExecutor& executor;
  Hearing& hearing;
  TrainerPort& trainer;
  OnlineCoachPort& coaches;
  MonitorPort& monitors;
  MatchControl& control;
};

class CycleScheduler {
 public:
  /// `sensor_rng` draws the see noise (the Server restarts it at the kick-off).
  CycleScheduler(const Options& options, const Clock& clock, Match& match, ScheduledParts parts,
                 Rng& sensor_rng, ServerStats& stats);

  /// Handles every datagram waiting on any socket now. Returns how many were handled.
  int poll();
  /// Sleeps until a datagram arrives on any socket or `until` (at most kMaxWait).
  void wait_for_datagrams(Clock::TimePoint until);
  /// The per-cycle messages (referee hear, sense_body, fullstate, hear, see, and (think) when
  /// `think`), then the coach messages and the global views.
  void send_sensors(bool think);
  /// Synch mode: sensors + (think), wait for the (done)s, then step.
  void run_synch_cycle();
  /// The second half of run_synch_cycle, starting now.
  void finish_synch_cycle() { finish_synch_cycle(clock_.now()); }
  /// Real-time mode: sensors, then receive until simulator_step ms have passed, then step.
  void run_realtime_cycle();
  /// Runs cycles until the match is over or `should_stop()` is true, then the last sensors.
  void run(const std::function<bool()>& should_stop);

  /// One step was made (synch mode without synch_see sees every 1/2/3 steps of it).
  void count_step() { ++step_count_; }
  /// The match proper starts: the see schedule restarts from there.
  void restart_see_schedule() { step_count_ = 0; }

 private:
  void finish_synch_cycle(Clock::TimePoint start);
  [[nodiscard]] bool see_due(PlayerSession& c) const;
  [[nodiscard]] bool all_done() const;

  const Options& options_;
  const Clock& clock_;
  Match& match_;
  ScheduledParts parts_;
  Rng& sensor_rng_;
  ServerStats& stats_;
  std::vector<net::Transport*> wait_list_;  ///< every socket, rebuilt by wait_for_datagrams()
  net::ReadySet ready_set_;                 ///< wait_for_datagrams' epoll set over wait_list_
  std::vector<std::uint8_t> ready_;         ///< per wait_list_ entry: readable at the last wait
  bool ready_hint_ = false;                 ///< ready_ is valid for the next poll()
  std::vector<PointingArm> arms_;           ///< send_sensors: the arms pointing this cycle (reused buffer)
  std::uint64_t step_count_ = 0;            ///< steps since start (also before kick-off): see timing
};

}  // namespace unison::server
