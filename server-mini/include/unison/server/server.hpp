#pragma once
// Server: the running unison-server. Owns the Match, the client sessions and their sockets, the
// sensors, the scheduler (synch and real-time), the fault injection and the logs.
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
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/clock.hpp"
#include "unison/base/expected.hpp"
#include "unison/base/rng.hpp"
#include "unison/logio/rcg.hpp"
#include "unison/logio/rcl.hpp"
#include "unison/net/transport.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/monitor.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/sensors.hpp"
#include "unison/server/session.hpp"
#include "unison/server/substitution.hpp"

namespace unison::server {

/// Counters of what the server dropped or refused (the per-cycle loop never throws).
struct ServerStats {
  std::uint64_t datagrams = 0;               ///< datagrams received on any socket
  std::uint64_t dropped_oversized = 0;       ///< longer than mini::max_datagram: dropped unread
  std::uint64_t dropped_binary = 0;          ///< control or non-ASCII bytes before the first NUL
  std::uint64_t bad_commands = 0;            ///< answered (error illegal_command_form) etc.
  std::uint64_t steps = 0;                   ///< Match steps run
  std::uint64_t synch_timeouts = 0;          ///< synch cycles that ended by mini::synch_timeout_ms
  std::uint64_t clients_gone = 0;            ///< clients given up after mini::synch_max_misses
  std::uint64_t says = 0, says_dropped = 0;  ///< says received / lost to mini::comm_* faults
};

/// A communication breakdown window [cycles of game time, end exclusive].
struct Breakdown {
  Cycle start = 0;
  Cycle end = 0;
};

class Server {
 public:
  using SocketFactory = std::function<Expected<std::unique_ptr<net::Transport>>()>;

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
  void step();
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
  [[nodiscard]] const TeamRegistry& registry() const { return registry_; }
  [[nodiscard]] const std::vector<PlayerType>& player_types() const { return types_; }
  [[nodiscard]] const std::vector<Breakdown>& breakdowns() const { return breakdowns_; }
  /// Players whose client is still connected (not gone, not bye).
  [[nodiscard]] int connected_players() const;
  [[nodiscard]] const Options& options() const { return options_; }
  /// The init-port's local endpoint (tests connect to it).
  [[nodiscard]] net::Endpoint player_endpoint() const { return init_port_->local_endpoint(); }
  /// The sensor state of a connected player (tests).
  [[nodiscard]] const SensorState* sensor_state(PlayerId id) const;
  /// A trainer is connected (it is waited for in synch mode while its eye is on).
  [[nodiscard]] bool has_trainer() const { return trainer_ != nullptr; }
  /// The player-type bookkeeping of a side (substitutions, types on the field).
  [[nodiscard]] const TypeBook& type_book(Side s) const { return books_[s == Side::Left ? 0 : 1]; }
  /// Stadium::substitute: `id` becomes player type `type` (its stamina, effort, recovery and
  /// capacity recovered) and every client is told: teammates and the own coach
  /// `(change_player_type U T)`, opponents and the other coach `(change_player_type U)`.
  void substitute(PlayerId id, int type);

 private:
  struct Client;
  struct Coach;
  struct Trainer;
  struct Monitor;
  struct Say {
    PlayerId from;
    Vec2 pos;
    std::string message;
  };

  void finish_synch_cycle(Clock::TimePoint start);
  void handle_init_port(const net::Datagram& d);
  void handle_client(Client& c, const net::Datagram& d);
  void handle_coach_port(const net::Datagram& d);
  void handle_coach(Coach& co, const net::Datagram& d);
  void handle_trainer_port(const net::Datagram& d);
  void handle_trainer(const net::Datagram& d);
  void trainer_command(std::string_view text);
  void trainer_move(std::string_view text);
  void trainer_change_player_type(std::string_view text);
  void send_trainer(std::string_view text);
  void coach_command(Coach& co, std::string_view text);
  void coach_say(Coach& co, std::string_view text);
  void coach_change_player_type(Coach& co, std::string_view text);
  void send_coach(Coach& co, std::string_view text);
  void send_coach_init(Coach& co);
  /// Queued coach messages that may be heard now go to the players (OnlineCoach queue).
  void deliver_coach_messages(std::string& buf);
  /// Drains the Match's events now (trainer / monitor mode changes are heard at once).
  void publish_events(bool immediate);
  void send_global_views(bool think);
  /// The trainer (ear on) and the online coaches hear a player's say at once.
  void observers_hear_say(const Client& c, const std::string& message);
  void monitor_command(Monitor& mon, std::string_view text);
  void send_monitor_msg(Monitor& mon, std::string_view text);
  /// Team::assignPlayerTypes at the first kick-off.
  void assign_types_at_kick_off();
  [[nodiscard]] std::optional<double> pointing_dir(PlayerId id) const;
  void execute(Client& c, const protocol::PlayerCommand& cmd);
  /// Closes the clients of players sent off (red card, monitor discard).
  void close_discarded_clients();
  void dispatch(Client& c, const protocol::PlayerCommand& cmd);
  void execute_queued();
  void send(net::Transport& t, const net::Endpoint& to, std::string_view text);
  void send(Client& c, std::string_view text);
  void flush(Client& c);
  void send_init_params(Client& c);
  void log_recv(const Client& c, std::string_view text);
  void deliver_says(Client& c, std::string& buf);
  void write_show();
  [[nodiscard]] protocol::ShowRecord build_show() const;
  [[nodiscard]] protocol::TeamScores team_scores() const;
  void send_monitor_shows();
  void handle_monitor(Monitor& mon, const net::Datagram& d);
  void update_faults();
  [[nodiscard]] bool in_breakdown() const;
  [[nodiscard]] bool all_done() const;
  Client* client_at(const net::Endpoint& e);

  Options options_;
  const Clock& clock_;
  std::unique_ptr<net::Transport> init_port_;
  std::unique_ptr<net::Transport> coach_port_;
  std::unique_ptr<net::Transport> trainer_port_;
  std::vector<net::Transport*> wait_list_;  ///< every socket, rebuilt by wait_for_datagrams()
  net::ReadySet ready_set_;                 ///< wait_for_datagrams' epoll set over wait_list_
  std::vector<std::uint8_t> ready_;         ///< per wait_list_ entry: readable at the last wait
  bool ready_hint_ = false;                 ///< ready_ is valid for the next poll()
  SocketFactory new_socket_;
  std::uint64_t seed_ = 0;
  SeededRng match_rng_;
  SeededRng sensor_rng_;
  SeededRng fault_rng_;
  std::vector<PlayerType> types_;
  std::unique_ptr<Match> match_;
  TeamRegistry registry_;
  std::vector<std::unique_ptr<Client>> clients_;
  std::vector<std::unique_ptr<Coach>> coaches_;
  std::vector<std::unique_ptr<Monitor>> monitors_;
  std::unique_ptr<Trainer> trainer_;
  std::array<TypeBook, 2> books_{};
  std::vector<std::string> trainer_says_;  ///< trainer (say ...) heard by players at the next sensors
  Cycle last_playon_start_ = 0;            ///< rcssserver M_last_playon_start (freeform windows)
  bool types_assigned_ = false;
  int recoveries_seen_ = 0;                 ///< Match::recoveries() whose hear-capacity refill is done
  std::vector<Say> says_;                   ///< says of the current cycle (heard at the next sensors)
  std::vector<Say> says_to_deliver_;        ///< says of the previous cycle, heard at this sensors
  std::vector<RefereeEvent> heard_events_;  ///< referee messages of the last step
  std::vector<PointingArm> arms_;           ///< send_sensors: the arms pointing this cycle (reused buffer)
  std::vector<PlayMode> pending_modes_;     ///< mode changes not yet in the rcg
  ServerStats stats_;
  std::uint64_t step_count_ = 0;  ///< steps since start (also before kick-off): see timing
  std::vector<Breakdown> breakdowns_;
  Cycle next_breakdown_ = 0;
  std::optional<logio::RcgWriter> rcg_;
  std::optional<logio::RclWriter> rcl_;
  std::string rcg_tmp_path_, rcl_tmp_path_, rcg_dir_, rcl_dir_, log_suffix_rcg_, log_suffix_rcl_;
  std::chrono::system_clock::time_point start_time_{};
  std::optional<protocol::TeamScores> last_team_written_;
  bool logs_closed_ = false;
  bool kicked_off_ = false;
  std::optional<PlayMode> last_mode_written_;
};

/// rcssserver's log file stem: "YYYYMMDDhhmmss-Left_S-vs-Right_S" (log_date_format + teams and
/// scores; a missing right team is "null"), or the fixed name when game_log_fixed.
std::string log_stem(const ServerParams& sp, std::chrono::system_clock::time_point start, const Match& m,
                     bool text_log);

}  // namespace unison::server
