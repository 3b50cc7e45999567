#pragma once
// The command executor: a player's datagram read with core/protocol's parser and applied to the
// match state (body commands through core/sim, the sensor-side commands, say, ear, clang,
// synch_see, bye ...), with rcssserver's replies. In synch mode the cycle's commands wait for
// the end of the cycle and run in player order. Private to server-mini.

#include <string_view>

#include "unison/net/transport.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/server_io.hpp"

namespace unison::server {

class GameLog;
class Hearing;
class OnlineCoachPort;
class PlayerSessions;
class TrainerPort;
struct PlayerSession;

class CommandExecutor {
 public:
  CommandExecutor(const Options& options, Match& match, PlayerSessions& sessions, Hearing& hearing,
                  TrainerPort& trainer, OnlineCoachPort& coaches, GameLog& log, ServerStats& stats);

  /// A datagram from player `c`: the commands before a bad one still run (rcssserver executes
  /// each command as it parses it), then (error illegal_command_form).
  void handle(PlayerSession& c, const net::Datagram& d);
  /// Synch mode, the end of a cycle: the queued commands, l1..l11 then r1..r11 (a fixed order of
  /// application, where rcssserver applies commands in arrival order).
  void execute_queued();

 private:
  void dispatch(PlayerSession& c, const protocol::PlayerCommand& cmd);
  void execute(PlayerSession& c, const protocol::PlayerCommand& cmd);
  void illegal(PlayerSession& c);

  const Options& options_;
  Match& match_;
  PlayerSessions& sessions_;
  Hearing& hearing_;
  TrainerPort& trainer_;
  OnlineCoachPort& coaches_;
  GameLog& log_;
  ServerStats& stats_;
};

}  // namespace unison::server
