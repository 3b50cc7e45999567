#pragma once
// The handshake on the player port (6000): (init TEAM ...) opens a player session from a port of
// its own (rcssserver Stadium::initPlayer), (reconnect TEAM UNUM) takes an existing slot back
// (reconnectPlayer), (dispinit ...) opens a monitor; every refusal is rcssserver 19's exact
// error reply (golden/errors/errors.txt). Private to server-mini.

#include <array>
#include <memory>
#include <string_view>

#include "unison/net/transport.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/server_io.hpp"
#include "unison/server/session.hpp"
#include "unison/server/substitution.hpp"

namespace unison::server {

class GameLog;
class MonitorPort;
class PlayerSessions;

class Handshake {
 public:
  Handshake(const Options& options, Match& match, PlayerSessions& sessions, MonitorPort& monitors,
            std::array<TypeBook, 2>& books, GameLog& log, std::unique_ptr<net::Transport> init_port,
            const SocketFactory& new_socket, ServerStats& stats);

  [[nodiscard]] net::Transport& init_port() const { return *init_port_; }
  /// A datagram on the player port.
  void handle(const net::Datagram& d);

 private:
  void init(const net::Datagram& d, std::string_view text);
  void reconnect(const net::Datagram& d, std::string_view text, const ReconnectRequest& rc);
  void error(const net::Datagram& d, std::string_view token);

  const Options& options_;
  Match& match_;
  PlayerSessions& sessions_;
  MonitorPort& monitors_;
  std::array<TypeBook, 2>& books_;
  GameLog& log_;
  std::unique_ptr<net::Transport> init_port_;
  const SocketFactory& new_socket_;
  ServerStats& stats_;
};

}  // namespace unison::server
