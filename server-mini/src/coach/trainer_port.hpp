#pragma once
// The trainer (offline coach) on port 6001 (rcssserver coach.cpp Coach, Stadium::parseCoachInit):
// refused with connected_offline_coach_without_coach_mode unless server::coach or
// server::coach_w_referee; then (init (version V)) -> (init ok) from a port of its own and the
// trainer commands (move, change_mode, look, check_ball, start, recover, ear, eye, team_names,
// say, change_player_type, compression, done), one per datagram. Private to server-mini.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "../synch_wait.hpp"
#include "unison/net/transport.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/server_io.hpp"

namespace unison::server {

class Hearing;
class GameLog;
class MatchControl;
class PlayerSessions;

class TrainerPort {
 public:
  TrainerPort(const Options& options, Match& match, const std::vector<PlayerType>& types,
              PlayerSessions& sessions, Hearing& hearing, GameLog& log, MatchControl& control,
              const SocketFactory& new_socket, ServerStats& stats);
  ~TrainerPort();

  void set_port(std::unique_ptr<net::Transport> port) { port_ = std::move(port); }
  /// The trainer port (6001), nullptr when there is none.
  [[nodiscard]] net::Transport* port() const { return port_.get(); }
  /// The connected trainer's own socket, nullptr when none is connected.
  [[nodiscard]] net::Transport* socket() const;
  [[nodiscard]] bool connected() const { return trainer_ != nullptr; }

  /// A datagram on 6001: the init (or a first command, which kicks off), else an error reply.
  void handle_port(const net::Datagram& d);
  /// A datagram from the connected trainer.
  void handle(const net::Datagram& d);
  /// The trainer's commands from a monitor (Monitor::parseCommand in coach mode): executed by a
  /// socket-less trainer of protocol 18 whose replies are returned instead of sent.
  std::vector<std::string> command_for_monitor(std::string_view text);

  /// With its ear on, the trainer hears a message (a player's say, its own say) at once.
  void hear(std::string_view message);
  /// With its ear on, the trainer hears the referee as (hear referee T MSG).
  void hear_referee(const RefereeEvent& e);
  /// With its eye on: (see_global ...) and, when `think`, (think).
  void send_global_view(bool think);
  /// Its eye is on and it has not said (done) this synch cycle.
  [[nodiscard]] bool awaited() const;
  /// Ends a synch cycle; true when the trainer is given up (its eye turned off).
  bool end_synch_cycle(int max_misses);

 private:
  struct Trainer;
  void command(std::string_view text);
  void move(std::string_view text);
  void change_player_type(std::string_view text);
  void send(std::string_view text);
  void illegal(std::string_view error);
  [[nodiscard]] bool reachable() const;

  const Options& options_;
  Match& match_;
  const std::vector<PlayerType>& types_;
  PlayerSessions& sessions_;
  Hearing& hearing_;
  GameLog& log_;
  MatchControl& control_;
  const SocketFactory& new_socket_;
  ServerStats& stats_;
  std::unique_ptr<net::Transport> port_;
  std::unique_ptr<Trainer> trainer_;
};

}  // namespace unison::server
