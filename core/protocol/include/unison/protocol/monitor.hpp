#pragma once
// Monitor protocol messages and the game-log records built from them (rcssserver
// serializermonitor.cpp, dispsender.cpp): (dispinit ...), (show ...), (playmode ...), (team ...),
// (msg ...). The rcg reader/writer of core/logio reuses these.
//
// Versions. A monitor asks with `(dispinit version N)`; the game log of version V writes the show
// lines of monitor version V-1 without the (pm ..)/(tm ..) parts:
//   monitor 3 / rcg 4: (s stamina effort recovery), (c 11 counts)
//   monitor 4 / rcg 5: (s ... capacity)
//   monitor 5 / rcg 6: (fp dist dir) after (v ..), a 12th count (change_focus)
// A real rcssserver 19 monitor v5 show (cut after the first player):
//   (show 189 (pm 24) (tm HELIOS_A HELIOS_B 1 0) ((b) -3.555 0.7438 0 0) ((l 1) 0 0x9 -49.4715
//    -0.021 -0 0 90.551 -90 (v h 180) (fp 0 0) (s 8000 1 1 130555) (f l 2)
//    (c 0 1 385 0 1 387 1 6 0 0 199 0)) ...)
// and a competition rcg 5 player with a pointing arm (px py after neck):
//   ((l 1) 0 0x9 -34 0 0 0 17.353 80 13.9024 14.3303 (v h 180) (s 8000 1 1 130600) (c ...))
//
// Numbers are kept as doubles and printed like rcssserver (ostream, 6 significant digits), so a
// parsed show re-serializes to the server's bytes ("-0" included). The parser accepts every
// variant above and records which optional parts were present; serialize_show(show) writes
// exactly those parts, serialize_show(show, format) writes what a given version carries.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/model/play_mode.hpp"

namespace unison::protocol {

// ---------------------------------------------------------------- dispinit

/// `(dispinit version 5)` -> 5; `(dispinit)` -> 1 (rcssserver's old monitor protocol).
Expected<int> parse_dispinit(std::string_view text);
/// `(dispinit version N)`; version 1 gives `(dispinit)`.
std::string serialize_dispinit(int version);

// ---------------------------------------------------------------- show

/// Ball in a show: position [m] and velocity [m/cycle], rcssserver field frame (y down).
struct ShowBall {
  double x = 0, y = 0, vx = 0, vy = 0;
  friend bool operator==(const ShowBall&, const ShowBall&) = default;
};

/// (fp dist dir): the v18 focus point, distance [m] and direction [deg] relative to the neck.
struct ShowFocusPoint {
  double dist = 0, dir = 0;
  friend bool operator==(const ShowFocusPoint&, const ShowFocusPoint&) = default;
};

/// Where a pointing arm points [m, field frame].
struct ShowPoint {
  double x = 0, y = 0;
  friend bool operator==(const ShowPoint&, const ShowPoint&) = default;
};

/// (c ...): the command counters rcssserver reports for each player.
struct ShowCounts {
  int kick = 0, dash = 0, turn = 0, catch_ = 0, move = 0, turn_neck = 0, change_view = 0, say = 0, tackle = 0,
      pointto = 0, attentionto = 0;
  std::optional<int> change_focus;  ///< monitor 5 / rcg 6 only
  friend bool operator==(const ShowCounts&, const ShowCounts&) = default;
};

/// Player state bits of the show's hex field (rcssserver types.h).
namespace player_state {
inline constexpr std::uint32_t kStand = 0x1, kKick = 0x2, kKickFault = 0x4, kGoalie = 0x8, kCatch = 0x10,
                               kCatchFault = 0x20, kBallToPlayer = 0x40, kPlayerToBall = 0x80,
                               kDiscard = 0x100, kLost = 0x200, kBallCollide = 0x400, kPlayerCollide = 0x800,
                               kTackle = 0x1000, kTackleFault = 0x2000, kBackPass = 0x4000,
                               kFreeKickFault = 0x8000, kPostCollide = 0x10000, kFoulCharged = 0x20000,
                               kYellowCard = 0x40000, kRedCard = 0x80000;
}  // namespace player_state

/// One ((side unum) type state x y vx vy body neck [px py] (v q w) [(fp d dir)] (s ...) [(f s u)] (c ...)).
struct ShowPlayer {
  PlayerId id;
  int type = 0;                               ///< heterogeneous player type id
  std::uint32_t state = 0;                    ///< player_state bits; 0 = not on the field
  double x = 0, y = 0;                        ///< [m]
  double vx = 0, vy = 0;                      ///< [m/cycle]
  double body = 0;                            ///< [deg] global body direction
  double neck = 0;                            ///< [deg] neck relative to body
  std::optional<ShowPoint> point;             ///< pointing target, while the arm points
  bool high_quality = true;                   ///< view quality h / l
  double view_width = 90;                     ///< [deg] 60 / 90 / 120 / 180 as rcssserver 19 prints it
  std::optional<ShowFocusPoint> focus_point;  ///< monitor 5 / rcg 6 only
  double stamina = 0, effort = 0, recovery = 0;
  std::optional<double> capacity;  ///< stamina capacity: monitor 4+ / rcg 5+
  std::optional<PlayerId> focus;   ///< (f side unum): the player's attentionto target
  ShowCounts counts;
  friend bool operator==(const ShowPlayer&, const ShowPlayer&) = default;
};

/// (tm ...) of a monitor show and the body of a (team ...) record: names ("null" when no team
/// connected, as rcssserver writes it), scores, and penalty shoot-out counts once any was taken.
struct TeamScores {
  std::string left = "null", right = "null";
  int score_l = 0, score_r = 0;
  struct Penalties {
    int score_l = 0, miss_l = 0, score_r = 0, miss_r = 0;
    friend bool operator==(const Penalties&, const Penalties&) = default;
  };
  std::optional<Penalties> penalties;
  friend bool operator==(const TeamScores&, const TeamScores&) = default;
};

struct ShowRecord {
  Cycle time = 0;
  std::optional<PlayMode> playmode;  ///< (pm N): monitor shows only, not game logs
  std::optional<TeamScores> teams;   ///< (tm ...): monitor shows only
  ShowBall ball;
  std::vector<ShowPlayer> players;  ///< in the order sent (rcssserver: l1..l11, r1..r11)
  friend bool operator==(const ShowRecord&, const ShowRecord&) = default;
};

/// What a show line carries, by monitor protocol version and destination.
struct ShowFormat {
  int version = 5;      ///< monitor protocol 3, 4 or 5 (= game log version - 1)
  bool monitor = true;  ///< monitor datagrams carry (pm N) (tm ...); game-log lines do not
};

/// Parses one show (the whole text must be the show; a trailing NUL is ignored). Errors name the
/// offset and token: "show: expected a number for player x, got ')' at offset 120".
Expected<ShowRecord> parse_show(std::string_view text);
/// Appends the show with exactly the optional parts it holds (re-serializes a parsed show to the
/// bytes it came from).
void append_show(std::string& out, const ShowRecord& show);
/// Appends the show as monitor/log version `format` carries it: parts the version lacks are left
/// out, parts it needs but the record lacks are written as 0 (pm/tm from `show` when present,
/// else play_on-less defaults: (pm 0) and null teams).
void append_show(std::string& out, const ShowRecord& show, const ShowFormat& format);
std::string serialize_show(const ShowRecord& show);
std::string serialize_show(const ShowRecord& show, const ShowFormat& format);

// ---------------------------------------------------------------- playmode, team, msg

/// `(playmode 3001 kick_off_r)`.
struct PlaymodeRecord {
  Cycle time = 0;
  PlayMode mode = PlayMode::Null;
  friend bool operator==(const PlaymodeRecord&, const PlaymodeRecord&) = default;
};
Expected<PlaymodeRecord> parse_playmode(std::string_view text);
std::string serialize_playmode(const PlaymodeRecord& r);

/// `(team 6000 HELIOS_A HELIOS_B 2 2)`, with ` pl_score pl_miss pr_score pr_miss` after a
/// penalty shoot-out started.
struct TeamRecord {
  Cycle time = 0;
  TeamScores teams;
  friend bool operator==(const TeamRecord&, const TeamRecord&) = default;
};
Expected<TeamRecord> parse_team(std::string_view text);
std::string serialize_team(const TeamRecord& r);

/// `(msg 6000 1 "(result 202612130536 HELIOS_A_2-vs-HELIOS_B_2)")`. board 1 = MSG_BOARD (referee,
/// result, recorded says), 2 = LOG_BOARD (recorded client commands). The text is everything between
/// the first and the last double quote: rcssserver writes it raw, so it may itself hold quotes
/// (a recorded `(say "...")`).
struct MsgRecord {
  Cycle time = 0;
  int board = 1;
  std::string text;
  friend bool operator==(const MsgRecord&, const MsgRecord&) = default;
};
Expected<MsgRecord> parse_msg(std::string_view text);
std::string serialize_msg(const MsgRecord& r);

}  // namespace unison::protocol
