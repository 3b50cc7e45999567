#pragma once
// TEST-ONLY reader of the rcssserver-19 golden physics traces
// (../shared/fixtures/rcssserver-19/golden/physics/*.txt[.gz], format in its README.txt).
// It extracts just what the core/sim replay needs: the server/player-type parameters, the
// trainer placements and mode changes, the players' commands per cycle and the (fullstate ...)
// numbers. It is deliberately minimal; the real protocol parser lives in core/protocol.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/model/commands.hpp"
#include "unison/model/params.hpp"

namespace unison::golden {

/// One player of a (fullstate ...): ((p l 1 [g] TYPE) X Y VX VY BODY NECK ... (stamina S E R C) [k|t|...])
struct FsPlayer {
  char side = 'l';
  int unum = 0;
  bool goalie = false;
  int type = 0;
  double x = 0, y = 0, vx = 0, vy = 0, body = 0, neck = 0;  // global; degrees
  double stamina = 0, effort = 0, recovery = 0, capacity = 0;
  std::vector<std::string> flags;  // "k", "t", ...
};

struct FullState {
  int time = 0;
  std::string pmode;
  std::array<int, 9> counts{};  // of the receiving player: kick dash turn catch move turn_neck view say ...
  double bx = 0, by = 0, bvx = 0, bvy = 0;
  std::vector<FsPlayer> players;
  int line = 0;  // trace line number
};

/// One client command of a player datagram, in datagram order.
struct PlayerCmd {
  std::optional<BodyCommand> body;
  std::optional<TurnNeck> neck;
};

struct Event {
  enum class Kind { MoveBall, MovePlayer, ChangeMode, PlayerDatagram, TrainerDone, FullStateMsg } kind{};
  int line = 0;
  std::string client;  // "t", "l1", "r1", ...
  // MoveBall / MovePlayer (global coordinates)
  double x = 0, y = 0;
  std::optional<double> angle_deg;
  std::optional<std::array<double, 2>> vel;
  char team_side = 'l';  // MovePlayer: 'l' for GoldL, 'r' for GoldR
  int unum = 0;
  std::string mode;              // ChangeMode
  std::vector<PlayerCmd> cmds;   // PlayerDatagram
  std::string datagram;          // PlayerDatagram text
  FullState fs;                  // FullStateMsg
};

struct Trace {
  std::string name;
  std::string server_cmd;
  bool referee = false;  // server::coach_w_referee=true
  ServerParams sp;
  PlayerType type0;
  std::vector<FullState> initial;  // the fullstates of the last cycle before "# BEGIN scenario"
  std::vector<Event> events;       // from "# BEGIN scenario" to "# END"
};

/// Reads a trace (.txt or .txt.gz). Errors name file:line.
Expected<Trace> read_trace(const std::string& path);

/// Parses a (fullstate ...) message.
Expected<FullState> parse_fullstate(const std::string& msg);

}  // namespace unison::golden
