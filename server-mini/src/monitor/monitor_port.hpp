#pragma once
// Monitors (rcssserver monitor.cpp, dispsender.cpp): after (dispinit [version N]) on the player
// port a monitor gets the parameters and then one (show ...) per step from a port of its own
// (versions 3-5 as core/protocol writes them), and may send rcssserver's monitor commands:
// (dispstart), (dispbye), (dispfoul X Y SIDE), (dispplayer SIDE UNUM X Y ANG),
// (dispdiscard SIDE UNUM), (dispcard SIDE UNUM yellow|red), (compression N), and in coach mode
// the trainer's start/change_mode/move/recover/check_ball. Replies come as (msg T 1 "...").
// Private to server-mini.

#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "unison/net/transport.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/server_io.hpp"

namespace unison::server {

class MatchControl;
class PlayerSessions;
class TrainerPort;

/// One monitor.
struct Monitor {
  int version = 1;
  std::unique_ptr<net::Transport> socket;
  std::optional<net::Endpoint> peer;  ///< none after (dispbye)
};

class MonitorPort {
 public:
  MonitorPort(const Options& options, Match& match, const std::vector<PlayerType>& types,
              PlayerSessions& sessions, TrainerPort& trainer, MatchControl& control, ServerStats& stats);

  /// A (dispinit [version N]) read on the init port: the monitor talks from `socket` to `peer`
  /// and gets the parameters at once (rcssserver parseMonitorInit: no init reply).
  void add(int version, const net::Endpoint& peer, std::unique_ptr<net::Transport> socket);
  /// Every monitor ever connected (index loops: handling may add one).
  [[nodiscard]] std::size_t size() const { return monitors_.size(); }
  Monitor& operator[](std::size_t i) { return *monitors_[i]; }

  void handle(Monitor& mon, const net::Datagram& d);
  /// The show of this step to every monitor.
  void send_shows();

 private:
  void command(Monitor& mon, std::string_view text);
  void send_msg(Monitor& mon, std::string_view text);
  void send(Monitor& mon, std::string_view text);

  const Options& options_;
  Match& match_;
  const std::vector<PlayerType>& types_;
  PlayerSessions& sessions_;
  TrainerPort& trainer_;
  MatchControl& control_;
  ServerStats& stats_;
  std::vector<std::unique_ptr<Monitor>> monitors_;
};

}  // namespace unison::server
