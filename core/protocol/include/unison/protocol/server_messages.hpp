#pragma once
// Typed server -> client messages (player, online coach, trainer), protocol versions 15-19:
// parse(text) -> message and to_string(message) -> the exact text rcssserver 19 sends.
// Absent parts are std::optional (never sentinels); every struct compares with == for round trips.
// Numbers are kept as doubles exactly as printed, so to_string(parse(s)) == s for real messages.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/model/commands.hpp"
#include "unison/model/params.hpp"

namespace unison::protocol {

enum class Card : std::uint8_t { None, Yellow, Red };

// ---------------------------------------------------------------- object names

enum class ObjectKind : std::uint8_t { Flag, Goal, Line, Ball, Player };

/// The name of a seen object: `(f c t)`, `(g r)`, `(l b)`, `(b)`, `(p "HELIOS_B" 3 goalie)`, and
/// the capitalised anonymous names `(F) (G) (B) (P)` rcssserver uses for objects outside the view
/// cone but within visible_distance.
struct ObjectName {
  ObjectKind kind = ObjectKind::Flag;
  bool out_of_view = false;  ///< capital name (F)/(G)/(B)/(P)
  std::string id{};  ///< flags/goals/lines: the tokens after f/g/l joined by ' ' ("c t", "r", "t l 10")
  std::optional<std::string> team{};  ///< players: team name when seen (quoted in the text)
  std::optional<Unum> unum{};         ///< players: uniform number when seen
  bool goalie = false;                ///< players: "goalie" marker
  friend bool operator==(const ObjectName&, const ObjectName&) = default;
};

// ---------------------------------------------------------------- see

/// One object of a (see ...) message, relative to the observer's head [m, deg].
/// Forms by count of numbers: dir | dist dir | dist dir point_dir | dist dir dist_chg dir_chg |
/// ... body head | ... body head point_dir; then the v13+ marker `t` (tackling) or `k` (kicked).
struct SeenObject {
  ObjectName name{};
  std::optional<double> dist{};       ///< [m]
  double dir = 0.0;                   ///< [deg]
  std::optional<double> dist_chg{};   ///< [m/cycle]
  std::optional<double> dir_chg{};    ///< [deg/cycle]
  std::optional<double> body{};       ///< [deg] body direction relative to the observer's head
  std::optional<double> head{};       ///< [deg] head direction relative to the observer's head
  std::optional<double> point_dir{};  ///< [deg] pointing direction
  bool tackle = false;                ///< `t`
  bool kick = false;                  ///< `k`
  friend bool operator==(const SeenObject&, const SeenObject&) = default;
};

/// `(see 12 ((f c) 49.4 48) ((g r) 92.8 23) ((b) 3.3 12 0 0) ((p "HELIOS_B" 3) 10.2 -5 0 0 180 170) ((l
/// t) 33.1 -80))`
struct See {
  Cycle time = 0;
  std::vector<SeenObject> objects{};
  friend bool operator==(const See&, const See&) = default;
};

// ---------------------------------------------------------------- see_global / ok look

/// One object of the coach/trainer's global view [m, m/cycle, deg, field frame].
struct GlobalObject {
  ObjectName name{};
  double x = 0.0;
  double y = 0.0;
  std::optional<double> vx{};
  std::optional<double> vy{};
  std::optional<double> body{};
  std::optional<double> neck{};
  std::optional<double> point_dir{};
  bool tackle = false;     ///< `t`
  bool kick = false;       ///< `k`
  bool foul = false;       ///< `f` (v14+: foul charged)
  Card card = Card::None;  ///< `y` / `r`
  friend bool operator==(const GlobalObject&, const GlobalObject&) = default;
};

/// `(see_global 0 ((g r) 52.5 0) ((g l) -52.5 0) ((b) 0 0 0 0) ((p "HELIOS_A" 1 goalie) -49 0 0 0 8 0))`
/// and the trainer's reply to (look): `(ok look 84 ((g r) 52.5 0) ...)` (look = true).
struct SeeGlobal {
  Cycle time = 0;
  bool look = false;
  std::vector<GlobalObject> objects{};
  friend bool operator==(const SeeGlobal&, const SeeGlobal&) = default;
};

// ---------------------------------------------------------------- sense_body

struct ArmState {
  int movable = 0;           ///< [cycles] until the arm can move
  int expires = 0;           ///< [cycles] until the pointing expires
  double target_dist = 0.0;  ///< [m]
  double target_dir = 0.0;   ///< [deg]
  int count = 0;
  friend bool operator==(const ArmState&, const ArmState&) = default;
};

/// `(sense_body 0 (view_mode high normal) (stamina 8000 1 130600) (speed 0 0) (head_angle 0)
///  (kick 0) (dash 0) (turn 0) (say 0) (turn_neck 0) (catch 0) (move 0) (change_view 0)
///  (change_focus 0) (arm (movable 0) (expires 0) (target 0 0) (count 0)) (focus (target none)
///  (count 0)) (tackle (expires 0) (count 0)) (collision none) (foul (charged 0) (card none))
///  (focus_point 0 0))`   (v18/v19; change_focus and focus_point are v18+)
struct SenseBody {
  Cycle time = 0;
  ViewQuality view_quality = ViewQuality::High;
  ViewWidth view_width = ViewWidth::Normal;
  double stamina = 0.0;
  double effort = 0.0;
  std::optional<double> stamina_capacity{};  ///< v13+
  double speed = 0.0;                        ///< [m/cycle]
  double speed_dir = 0.0;                    ///< [deg] relative to the head
  double head_angle = 0.0;                   ///< [deg] relative to the body
  int kick = 0, dash = 0, turn = 0, say = 0, turn_neck = 0, catch_count = 0, move = 0, change_view = 0;
  std::optional<int> change_focus{};  ///< v18+
  ArmState arm{};
  std::optional<PlayerId> focus_target{};  ///< attentionto target; nullopt = none
  int focus_count = 0;
  int tackle_expires = 0;
  int tackle_count = 0;
  bool collision_ball = false;
  bool collision_player = false;
  bool collision_post = false;
  std::optional<int> foul_charged{};  ///< v14+ (foul (charged N) (card C))
  Card card = Card::None;
  std::optional<double> focus_point_dist{};  ///< v18+ [m]
  std::optional<double> focus_point_dir{};   ///< v18+ [deg]
  friend bool operator==(const SenseBody&, const SenseBody&) = default;
};

// ---------------------------------------------------------------- fullstate

/// A player in (fullstate ...): `((p l 1 g 0) -3 -37 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600))`
struct FullstatePlayer {
  Side side = Side::Left;
  Unum unum = 0;
  bool goalie = false;
  int type = 0;
  double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;      ///< [m, m/cycle] global frame
  double body = 0.0, neck = 0.0;                    ///< [deg] global body, neck relative to body
  std::optional<double> point_dist{};               ///< arm pointing target [m] (when pointing)
  std::optional<double> point_dir{};                ///< [deg]
  bool tackle = false, kick = false, foul = false;  ///< `t` / `k` / `f`
  Card card = Card::None;                           ///< `y` / `r`
  std::optional<double> focus_dist{};               ///< v18 (focus_point D A)
  std::optional<double> focus_dir{};
  double stamina = 0.0, effort = 0.0, recovery = 0.0;
  std::optional<double> capacity{};  ///< v13+
  friend bool operator==(const FullstatePlayer&, const FullstatePlayer&) = default;
};

/// `(fullstate 0 (pmode before_kick_off) (vmode high normal) (count 0 0 0 0 0 0 0 0 0) (arm (movable 0)
///  (expires 0) (target 0 0) (count 0)) (score 0 0) ((b) 0 0 0 0) ((p l 1 0) -3 -37 0 0 0 0
///  (focus_point 0 0) (stamina 8000 1 1 130600)))`
struct Fullstate {
  Cycle time = 0;
  std::string play_mode{};
  ViewQuality view_quality = ViewQuality::High;
  ViewWidth view_width = ViewWidth::Normal;
  std::vector<int> counts{};  ///< kick dash turn catch move turn_neck change_view say [change_focus]
  ArmState arm{};
  int score_left = 0, score_right = 0;
  double ball_x = 0.0, ball_y = 0.0, ball_vx = 0.0, ball_vy = 0.0;
  std::vector<FullstatePlayer> players{};
  friend bool operator==(const Fullstate&, const Fullstate&) = default;
};

// ---------------------------------------------------------------- hear

/// Every (hear ...) form rcssserver 19 sends:
///   `(hear 0 referee kick_off_l)`          player, referee (message is an atom)
///   `(hear referee 0 play_on)`             trainer, referee (time after the sender)
///   `(hear 11 self "PagXs9")`              own say
///   `(hear 1 172 our 1 "RCdb")` / `(hear 1 -30 opp "x")` full form with direction
///   `(hear 5 our 3)` / `(hear 5 opp)`      v8+ short form (message not understood)
///   `(hear 5 -30 "msg")`                   v7 form (direction, message)
///   `(hear 0 (p "HELIOS_B" 1 goalie) "...")` online coach / trainer hearing a player
///   `(hear 20 online_coach_left "msg")` / `(hear 20 online_coach_right (clang ...))` coach messages
struct Hear {
  enum class From : std::uint8_t { Referee, Self, Player, Teammate, Opponent, Coach, ObservedPlayer };
  Cycle time = 0;
  From from = From::Referee;
  bool time_after_sender = false;        ///< trainer form `(hear referee T msg)`
  std::optional<double> dir{};           ///< [deg] Player/Teammate/Opponent full form
  std::optional<Unum> unum{};            ///< Teammate, ObservedPlayer
  std::string sender{};                  ///< Coach: "online_coach_left" ...; ObservedPlayer: team name
  bool goalie = false;                   ///< ObservedPlayer
  std::optional<std::string> message{};  ///< content (without quotes when quoted)
  bool quoted = true;                    ///< false: referee atom or raw clang s-expression
  friend bool operator==(const Hear&, const Hear&) = default;
};

// ---------------------------------------------------------------- connection and misc

/// Player init reply `(init l 11 before_kick_off)`; online coach `(init l ok)`; trainer `(init ok)`.
struct InitReply {
  std::optional<Side> side{};
  std::optional<Unum> unum{};  ///< players only
  std::string play_mode{};     ///< players; "ok" for coaches (kept as the literal)
  friend bool operator==(const InitReply&, const InitReply&) = default;
};
/// `(reconnect l play_on)`
struct ReconnectReply {
  Side side = Side::Left;
  std::string play_mode{};
  friend bool operator==(const ReconnectReply&, const ReconnectReply&) = default;
};
/// `(server_param (audio_cut_dist 50)(auto_mode 0)...)`. `version` says which subset was/is
/// sent: 18 (v15-18 players, trainer), 19 (v19 players), kParamsForMonitor (monitor, rcg).
struct ServerParamMsg {
  ServerParams params{};
  int version = 18;
  friend bool operator==(const ServerParamMsg&, const ServerParamMsg&) = default;
};
struct PlayerParamMsg {
  PlayerParams params{};
  friend bool operator==(const PlayerParamMsg&, const PlayerParamMsg&) = default;
};
/// `(player_type (id 0)(player_speed_max 1.05)...)`; v19 adds the four *_noise_rate fields.
struct PlayerTypeMsg {
  PlayerType type{};
  int version = 18;
  friend bool operator==(const PlayerTypeMsg&, const PlayerTypeMsg&) = default;
};
struct Think {
  friend bool operator==(const Think&, const Think&) = default;
};
/// `(ok synch_see)`, `(ok clang (ver 7 8))`, `(ok change_player_type 1 0)`, `(ok eye on)`,
/// `(ok check_ball 0 in_field)`, `(ok recover)\n`: the command and its exact remaining text.
struct Ok {
  std::string command{};
  std::string rest{};  ///< source text after the command, e.g. "(ver 7 8)" or "1 0"; "" if none
  friend bool operator==(const Ok&, const Ok&) = default;
};
/// `(error illegal_command_form)`, `(error no team with name X)`: the text after "error ".
struct ErrorMsg {
  std::string text{};
  friend bool operator==(const ErrorMsg&, const ErrorMsg&) = default;
};
/// `(warning moving_to_opponent_field)`, `(warning compression_unsupported)`.
struct Warning {
  std::string text{};
  friend bool operator==(const Warning&, const Warning&) = default;
};
/// Teammates: `(change_player_type 11 6)`; opponents: `(change_player_type 11)`.
struct ChangePlayerType {
  Unum unum = 0;
  std::optional<int> type{};
  friend bool operator==(const ChangePlayerType&, const ChangePlayerType&) = default;
};
/// `(score 120 1 0)`: time, our, their.
struct Score {
  Cycle time = 0;
  int our = 0;
  int opp = 0;
  friend bool operator==(const Score&, const Score&) = default;
};
/// To the online coach: `(clang (ver (p "HELIOS_A" 9) 7 8))` (a player's supported clang versions).
struct ClangVer {
  std::string team{};
  Unum unum = 0;
  bool goalie = false;
  int min = 0;
  int max = 0;
  friend bool operator==(const ClangVer&, const ClangVer&) = default;
};

using ServerMessage =
    std::variant<InitReply, ReconnectReply, ServerParamMsg, PlayerParamMsg, PlayerTypeMsg, See, SenseBody,
                 Hear, Fullstate, Think, Ok, ErrorMsg, Warning, ChangePlayerType, Score, SeeGlobal, ClangVer>;

/// The message's kind as its head word ("see", "sense_body", "ok look" is "ok_look").
std::string_view kind_name(const ServerMessage& m);

/// Parses one server datagram (trailing NULs ignored). Errors name the offending token and offset.
/// `version` is the client's protocol version (15-19) or kParamsForMonitor for monitor/rcg texts.
Expected<ServerMessage> parse_server_message(std::string_view text, int version = 18);

Expected<See> parse_see(std::string_view text);
Expected<SenseBody> parse_sense_body(std::string_view text);
Expected<ServerParamMsg> parse_server_param(std::string_view text);
Expected<PlayerParamMsg> parse_player_param(std::string_view text);
Expected<PlayerTypeMsg> parse_player_type(std::string_view text);

/// The exact text rcssserver sends (without the trailing NUL).
std::string to_string(const ServerMessage& m);
void append(std::string& out, const See& m);
void append(std::string& out, const SenseBody& m);

/// `(server_param ...)` with exactly the parameters a client of `version` gets.
std::string serialize(const ServerParams& p, int version);
std::string serialize(const PlayerParams& p);
std::string serialize(const PlayerType& t, int version);

std::string_view view_width_name(ViewWidth w);
std::string_view view_quality_name(ViewQuality q);
std::optional<ViewWidth> parse_view_width(std::string_view s);
std::optional<ViewQuality> parse_view_quality(std::string_view s);

}  // namespace unison::protocol
