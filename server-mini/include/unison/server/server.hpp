#pragma once
// Server: the running unison-server, the composition of its parts (server-mini/src/): the Match,
// the session table and the handshake on the player port, the command executor, hearing, the
// cycle scheduler (synch and real-time), the trainer, online-coach and monitor front ends and
// the game logs. Server wires them and does what spans several of them: the step, the referee's
// events, the player-type substitutions.
//
// Sockets come in as core/net Transports (UDP in the app, MemoryTransport in unit tests): the
// player port (6000), optionally the trainer (6001) and online-coach (6002) ports, and a factory
// for the per-client socket rcssserver opens for every player (replies come from it, and the
// client talks to it after init).
//
// Per cycle a player receives, in this order (SPEC §0.1): the replies to its datagrams (sent at
// once), the referee's hear from the step, sense_body, fullstate (if on), player hear, see (every
// 1/2/3 steps for narrow/normal/wide in synch_see mode), and (think) in synch mode.

#include <array>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "unison/base/clock.hpp"
#include "unison/base/expected.hpp"
#include "unison/base/rng.hpp"
#include "unison/net/transport.hpp"
#include "unison/server/match.hpp"
#include "unison/server/match_control.hpp"
#include "unison/server/options.hpp"
#include "unison/server/sensors.hpp"
#include "unison/server/server_io.hpp"
#include "unison/server/session.hpp"
#include "unison/server/substitution.hpp"

namespace unison::server {

class CommandExecutor;
class CycleScheduler;
class GameLog;
class Handshake;
class Hearing;
class MonitorPort;
class OnlineCoachPort;
class PlayerSessions;
class TrainerPort;

class Server : private MatchControl {
 public:
  using SocketFactory = server::SocketFactory;

  /// `player_port` receives (init)/(reconnect); `new_socket` opens one socket per client.
  Server(const Options& options, std::unique_ptr<net::Transport> player_port, SocketFactory new_socket,
         const Clock& clock);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Online coach port (6002): `(init TEAM (version V))` -> `(init l ok)`; then (done)/(eye)...
  void set_coach_port(std::unique_ptr<net::Transport> port);
  /// Trainer port (6001): refused with connected_offline_coach_without_coach_mode unless
  /// server::coach or server::coach_w_referee; then (init (version V)) -> (init ok) from a port
  /// of its own and the trainer commands of coach.cpp (move, change_mode, look, check_ball,
  /// start, recover, ear, eye, team_names, say, change_player_type, compression, done).
  /// In coach mode without coach_w_referee the match has no referee (Stadium::init deletes them).
  void set_trainer_port(std::unique_ptr<net::Transport> port);

  /// Opens the rcg (server::game_logging) and rcl (server::text_logging) in game_log_dir /
  /// text_log_dir as "incomplete.rcg"/".rcl"; close_logs() renames them rcssserver-style.
  /// `start` is the wall time the match started (file names use it).
  Expected<void> open_logs(std::chrono::system_clock::time_point start);
  /// Writes the result, closes and renames the logs. Idempotent. Returns the final rcg path
  /// (empty when not logging).
  Expected<std::string> close_logs();

  /// Handles every datagram waiting on any socket now. Returns how many were handled.
  int poll();
  /// Sleeps until a datagram arrives on any socket or `until` (at most 20 ms).
  void wait_for_datagrams(Clock::TimePoint until);
  /// Sends the per-cycle messages of this step (referee hear, sense_body, fullstate, hear, see,
  /// and (think) when `think`).
  void send_sensors(bool think);
  /// One Match step, the fault schedule, then the game log of the step.
  void step() override;
  /// Synch mode: sensors + (think), wait for every connected player's (done) (at most
  /// mini::synch_timeout_ms; a client that misses mini::synch_max_misses cycles in a row is
  /// given up), then step. Before kick-off a cycle lasts at least
  /// mini::before_kick_off_step_ms while time is 0 (rcssserver sleeps 50 ms).
  void run_synch_cycle();
  /// The second half of run_synch_cycle (wait for the (done)s, then step), for a driver that
  /// sends the sensors itself right after each step, as rcssserver's loop does (step, sensors,
  /// think, wait): the golden replays, where a client connecting within a cycle must not get
  /// that cycle's sensors.
  void finish_synch_cycle();
  /// Real-time mode: sensors, then receive until simulator_step ms have passed, then step.
  void run_realtime_cycle();
  /// Runs cycles until the match is over or `should_stop()` is true; then closes the logs.
  Expected<std::string> run(const std::function<bool()>& should_stop);

  [[nodiscard]] const Match& match() const { return *match_; }
  Match& match() { return *match_; }
  [[nodiscard]] const ServerStats& stats() const { return stats_; }
  [[nodiscard]] const TeamRegistry& registry() const;
  [[nodiscard]] const std::vector<PlayerType>& player_types() const { return types_; }
  [[nodiscard]] const std::vector<Breakdown>& breakdowns() const;
  /// Players whose client is still connected (not gone, not bye).
  [[nodiscard]] int connected_players() const;
  [[nodiscard]] const Options& options() const { return options_; }
  /// The init-port's local endpoint (tests connect to it).
  [[nodiscard]] net::Endpoint player_endpoint() const;
  /// The sensor state of a connected player (tests).
  [[nodiscard]] const SensorState* sensor_state(PlayerId id) const;
  /// A trainer is connected (it is waited for in synch mode while its eye is on).
  [[nodiscard]] bool has_trainer() const;
  /// The player-type bookkeeping of a side (substitutions, types on the field).
  [[nodiscard]] const TypeBook& type_book(Side s) const { return books_[s == Side::Left ? 0 : 1]; }
  /// Stadium::substitute: `id` becomes player type `type` (its stamina, effort, recovery and
  /// capacity recovered) and every client is told: teammates and the own coach
  /// `(change_player_type U T)`, opponents and the other coach `(change_player_type U)`.
  void substitute(PlayerId id, int type) override;

 private:
  void publish_events(bool immediate) override;
  void assign_types_at_kick_off() override;

  Options options_;
  const Clock& clock_;
  SocketFactory new_socket_;
  std::uint64_t seed_ = 0;
  SeededRng match_rng_;
  SeededRng sensor_rng_;
  SeededRng fault_rng_;
  std::vector<PlayerType> types_;
  std::unique_ptr<Match> match_;
  std::array<TypeBook, 2> books_{};
  ServerStats stats_;
  bool types_assigned_ = false;
  bool kicked_off_ = false;
  // The parts, in the order they are built (each borrows those above it).
  std::unique_ptr<GameLog> log_;
  std::unique_ptr<PlayerSessions> sessions_;
  std::unique_ptr<Hearing> hearing_;
  std::unique_ptr<TrainerPort> trainer_;
  std::unique_ptr<OnlineCoachPort> coaches_;
  std::unique_ptr<MonitorPort> monitors_;
  std::unique_ptr<Handshake> handshake_;
  std::unique_ptr<CommandExecutor> executor_;
  std::unique_ptr<CycleScheduler> scheduler_;
};

/// rcssserver's log file stem: "YYYYMMDDhhmmss-Left_S-vs-Right_S" (log_date_format + teams and
/// scores; a missing right team is "null"), or the fixed name when game_log_fixed.
std::string log_stem(const ServerParams& sp, std::chrono::system_clock::time_point start, const Match& m,
                     bool text_log);

}  // namespace unison::server
