#pragma once
// The session table: one PlayerSession per connected player client (its socket, sensor state,
// ears, hear capacity, synch bookkeeping), kept sorted l1..l11, r1..r11, and the team registry
// (rcssserver's Stadium player list and RemoteClient). Private to server-mini.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/net/transport.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/sensors.hpp"
#include "unison/server/session.hpp"

namespace unison::server {

/// The clang versions a player announced with (clang (ver MIN MAX)).
struct ClangVersions {
  int min = 0;
  int max = 0;
};

/// One player client.
struct PlayerSession {
  PlayerId id{};
  bool goalie = false;
  std::string team;
  std::unique_ptr<net::Transport> socket;
  net::Endpoint peer;
  SensorState sensor;
  bool connected = true;  ///< false after (bye) or when given up in synch mode
  bool done = false;      ///< (done) received this synch cycle
  bool waited = false;    ///< sent (think) this synch cycle: its (done) is waited for
  int misses = 0;         ///< consecutive synch cycles without (done)
  bool ear_our = true, ear_opp = true;
  bool partial_our = false, partial_opp = false;  ///< (ear (on ... partial)): short forms only
  int hear_cap_our = 1, hear_cap_opp = 1;         ///< hear capacity per team (hear_max)
  double see_acc_ms = 0.0;             ///< real-time mode without synch_see: time towards the next see [ms]
  int see_count = 0;                   ///< synch_see: cycles since the last see (rcssserver M_sendcnt)
  bool hold = false;                   ///< send_sensors: messages go to the outbox until flush()
  std::vector<std::string> outbox;     ///< NUL-terminated messages held (buffers reused)
  std::size_t outbox_n = 0;            ///< how many of outbox are held
  std::optional<ClangVersions> clang;  ///< (clang (ver MIN MAX)); none = never sent
  /// Synch mode: the cycle's commands, executed at the end of the cycle in player order (see
  /// CommandExecutor::execute_queued) so that the same commands give the same match.
  std::vector<protocol::PlayerCommand> queued;

  /// Sends one message (NUL-terminated) at once, or holds it for flush() while `hold`.
  void send(std::string_view text);
  /// Sends the held messages back to back (one burst) and stops holding.
  void flush();
};

class PlayerSessions {
 public:
  PlayerSessions(const Options& options, Match& match, const std::vector<PlayerType>& types);

  /// Every session ever opened (index loops: handling a datagram may add one, never removes one).
  [[nodiscard]] std::size_t size() const { return sessions_.size(); }
  PlayerSession& operator[](std::size_t i) { return *sessions_[i]; }
  [[nodiscard]] const std::vector<std::unique_ptr<PlayerSession>>& all() const { return sessions_; }

  /// Adds a session and keeps the table sorted by PlayerId; returns the added one.
  PlayerSession& add(std::unique_ptr<PlayerSession> session);
  /// The connected session whose client talks from `e`.
  PlayerSession* at_endpoint(const net::Endpoint& e);
  /// The session of player `id` (connected or not).
  [[nodiscard]] const PlayerSession* find(PlayerId id) const;
  [[nodiscard]] int connected() const;
  /// The sensor state of a connected player.
  [[nodiscard]] const SensorState* sensor_state(PlayerId id) const;

  /// server_param, player_param and the player types, in the client's protocol version.
  void send_init_params(PlayerSession& s);
  /// (bye): the slot becomes free for a reconnect and the player leaves the field.
  void leave(PlayerSession& s);
  /// Player::discard disables the player, which closes its connection (RemoteClient::close); the
  /// slot stays taken, and a red-carded player's reconnect is refused.
  void close_discarded();
  /// One step of the pointing arms (Arm: movable after point_to_ban, expires after point_to_duration).
  void advance_arms();
  /// VisualSenderCoachV8::calcPointDir: the global direction player `id` points to [deg, rounded].
  [[nodiscard]] std::optional<double> pointing_dir(PlayerId id) const;

  TeamRegistry& registry() { return registry_; }
  [[nodiscard]] const TeamRegistry& registry() const { return registry_; }

 private:
  const Options& options_;
  Match& match_;
  const std::vector<PlayerType>& types_;
  TeamRegistry registry_;
  std::vector<std::unique_ptr<PlayerSession>> sessions_;
};

}  // namespace unison::server
