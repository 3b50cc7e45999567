#pragma once
// One match as the analysis sees it: every show of an rcg (ball, the 22 players' positions and
// state bits, the play mode in force) and, when an rcl is given, the players' kick / tackle /
// catch commands and the referee's calls, all on one clock.
//
// The clock. rcssserver writes a show after every simulation step; while the game clock stands
// still (after a goal, during a foul's pause, before the kick-off) it writes several shows with
// the same time, one per step of stoppage time. Frame::stime numbers those repeated shows 0, 1, ...
// which is exactly the stoppage counter the rcl prefixes ("254,51<TAB>..."). A command the rcl
// logs at (t, st) was received while the server stood at (t, st) and is executed by the next
// step, whose result is the first show with a (time, stime) key greater than (t, st)
// (frame_after()). On the HELIOS fixture this puts 1283 of the 1296 rcl kicks on a show whose
// player carries the kick bit, and every kick bit of the rcg on an rcl kick; the other 13 were sent
// by players just fouled (FOUL_CHARGED), whose commands rcssserver drops (tests/unit/logstats).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/model/params.hpp"
#include "unison/model/play_mode.hpp"

namespace unison::logstats {

inline constexpr int kSlots = 2 * kMaxPlayers;  ///< left 1..11 at 0..10, right 1..11 at 11..21

constexpr int slot_of(Side side, Unum unum) { return (side == Side::Right ? kMaxPlayers : 0) + unum - 1; }
constexpr PlayerId player_of_slot(int slot) {
  return slot < kMaxPlayers ? PlayerId{Side::Left, slot + 1} : PlayerId{Side::Right, slot - kMaxPlayers + 1};
}

/// One player in one show: rcssserver state bits (0 = not on the field) and position [m, field
/// frame: x towards the right goal, y down].
struct PlayerFrame {
  std::uint32_t state = 0;
  float x = 0, y = 0;
  float vx = 0, vy = 0;   ///< [m/cycle]
  float body = 0;         ///< [deg] global body direction
  std::uint8_t type = 0;  ///< heterogeneous player type id
};

struct BallFrame {
  double x = 0, y = 0;    ///< [m]
  double vx = 0, vy = 0;  ///< [m/cycle]
};

/// One show of the rcg.
struct Frame {
  Cycle time = 0;
  int stime = 0;                   ///< index among the shows of the same time (rcssserver's stoppage counter)
  PlayMode mode = PlayMode::Null;  ///< the play mode in force when this show was written
  int score_l = 0, score_r = 0;    ///< the score in force
  BallFrame ball;
  std::array<PlayerFrame, kSlots> players{};
  std::size_t line = 0;  ///< rcg line of this show
};

/// The body commands of the rcl that touch the ball, and (bye).
enum class CommandKind : std::uint8_t { Kick, Tackle, Catch, Bye };

struct PlayerCommand {
  Cycle time = 0;
  int stime = 0;
  PlayerId player;
  CommandKind kind = CommandKind::Kick;
  std::size_t line = 0;  ///< rcl line
};

/// "(referee goal_l_1)" at (time, stime).
struct RefereeCall {
  Cycle time = 0;
  int stime = 0;
  std::string message;
};

/// A communication breakdown of unison-server (mini::comm_breakdown_every): the rcg line
/// `(msg T 1 "(comm_breakdown START END)")`; no player hears a teammate in cycles START..END.
struct CommBreakdown {
  Cycle start = 0, end = 0;
  [[nodiscard]] bool covers(Cycle t) const { return t >= start && t <= end; }
};

/// A line the lenient reader skipped.
struct Warning {
  std::string text;  ///< "file:line: message"
};

struct GameLog {
  std::string rcg_path, rcl_path;  ///< rcl_path empty when no rcl was given
  int version = 0;                 ///< rcg version 4, 5 or 6
  std::string left_name = "null", right_name = "null";
  int score_l = 0, score_r = 0;       ///< from the last (team ...) record
  std::optional<std::string> result;  ///< the (msg ... "(result ...)") text, if any
  std::vector<Frame> frames;
  std::vector<PlayerCommand> commands;    ///< rcl only, in file order
  std::vector<RefereeCall> referee;       ///< rcl only
  std::vector<CommBreakdown> breakdowns;  ///< unison-server's comm breakdown windows, in order
  std::vector<PlayerType> player_types;   ///< the rcg's (player_type ...) records (v5+), by id
  ServerParams server;                    ///< the rcg's (server_param ...) record (v5+), else the defaults
  std::vector<Warning> warnings;
  [[nodiscard]] bool has_rcl() const { return !rcl_path.empty(); }
  [[nodiscard]] const std::string& team_name(Side s) const {
    return s == Side::Right ? right_name : left_name;
  }
  /// Whether cycle t lies in a communication breakdown window.
  [[nodiscard]] bool in_breakdown(Cycle t) const {
    for (const auto& b : breakdowns)
      if (b.covers(t)) return true;
    return false;
  }
};

/// Index of the first frame whose (time, stime) is greater than (time, stime): the show that holds
/// the result of a command logged at (time, stime). frames.size() if there is none.
std::size_t frame_after(const std::vector<Frame>& frames, Cycle time, int stime);

struct LoadOptions {
  /// false (default): the first bad line ends the load with "file:line: ..." (a truncated or
  /// corrupt log is an error). true: bad lines become warnings and are skipped.
  bool lenient = false;
};

/// Reads an rcg (plain or gzip, versions 4-6) and optionally its rcl. Errors name the file and line:
/// "x.rcg:1: not an rcg file (no ULG header)", "x.rcg.gz:812: truncated gzip data ...",
/// "x.rcl:3: not an rcl file ...", "x.rcg: no show records", and an rcl whose team names match
/// neither team of the rcg ("x.rcl:1: team 'FOO' is not in the rcg (HELIOS_A vs HELIOS_B)").
Expected<GameLog> load_game(const std::string& rcg_path, const std::string& rcl_path = {},
                            const LoadOptions& options = {});

}  // namespace unison::logstats
