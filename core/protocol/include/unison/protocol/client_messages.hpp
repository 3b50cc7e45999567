#pragma once
// Typed client -> server commands: players (player_commands) and online coach / trainer
// (coach_commands). One datagram holds one or more commands, e.g.
//   `(kick 100 -83.6192)(turn_neck 110)(attentionto our 2)(done)`
// so a datagram parses to a std::vector of command variants. The body commands reuse the model's
// Dash/Turn/Kick/Tackle/Catch/Move/TurnNeck (core/model commands.hpp).
//
// Canonical text (to_string) differs from what a client may send only where the model type does
// not keep the spelling: a bipedal dash is written left leg first, a tackle foul flag as
// true/false, `(move (X Y))` as `(move X Y)`, and numbers in ostream format.
//
// Known difference from rcssserver: its `say` reads an unquoted message up to the end of the
// datagram (`(say hi)(done)` is one say "hi)(done"); here an unquoted say is one atom.

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/model/commands.hpp"

namespace unison::protocol {

// ---------------------------------------------------------------- player commands

/// `(init HELIOS_A (version 18))`, goalie `(init HELIOS_A (version 18) (goalie))`.
struct PlayerInit {
  std::string team{};
  std::optional<double> version{};  ///< as sent; rcssserver reads a double ("(version 18)")
  bool goalie = false;
  friend bool operator==(const PlayerInit&, const PlayerInit&) = default;
};
/// `(reconnect HELIOS_A 11)`
struct Reconnect {
  std::string team{};
  std::optional<Unum> unum{};
  friend bool operator==(const Reconnect&, const Reconnect&) = default;
};
struct Bye {
  friend bool operator==(const Bye&, const Bye&) = default;
};
/// `(say "PaihsN")`; quoted = false for the old unquoted form `(say hello)`.
struct Say {
  std::string message{};
  bool quoted = true;
  friend bool operator==(const Say&, const Say&) = default;
};
/// `(change_view wide)`, `(change_view normal low)`
struct ChangeView {
  ViewWidth width = ViewWidth::Normal;
  std::optional<ViewQuality> quality{};
  friend bool operator==(const ChangeView&, const ChangeView&) = default;
};
/// v18 `(change_focus DistMoment DirMoment)` [m, deg]
struct ChangeFocus {
  double dist = 0.0;
  double dir = 0.0;
  friend bool operator==(const ChangeFocus&, const ChangeFocus&) = default;
};
/// `(attentionto our 2)`, `(attentionto opp 7)`, `(attentionto l 3)`, `(attentionto TeamName 4)`,
/// `(attentionto off)` (team = nullopt).
struct AttentionTo {
  std::optional<std::string> team{};  ///< "our", "opp", "l", "r" or a team name
  Unum unum = 0;
  friend bool operator==(const AttentionTo&, const AttentionTo&) = default;
};
/// `(pointto 20.5 -30)` [m, deg] or `(pointto off)`.
struct PointTo {
  std::optional<double> dist{};  ///< nullopt = off
  double dir = 0.0;
  friend bool operator==(const PointTo&, const PointTo&) = default;
};
struct SenseBodyRequest {
  friend bool operator==(const SenseBodyRequest&, const SenseBodyRequest&) = default;
};
struct ScoreRequest {
  friend bool operator==(const ScoreRequest&, const ScoreRequest&) = default;
};
struct Done {
  friend bool operator==(const Done&, const Done&) = default;
};
/// `(ear (off opp))`, `(ear (on our complete))`, `(ear (on))`; the coach/trainer form `(ear on)`.
struct Ear {
  bool on = true;
  bool parenthesized = true;          ///< false: coach/trainer `(ear on)`
  std::optional<std::string> team{};  ///< our, opp, l, r or a team name
  std::optional<std::string> mode{};  ///< partial or complete
  friend bool operator==(const Ear&, const Ear&) = default;
};
/// `(clang (ver 7 8))`
struct Clang {
  int min = 0;
  int max = 0;
  friend bool operator==(const Clang&, const Clang&) = default;
};
struct SynchSee {
  friend bool operator==(const SynchSee&, const SynchSee&) = default;
};
/// `(compression 1)`
struct Compression {
  int level = 0;
  friend bool operator==(const Compression&, const Compression&) = default;
};
/// `(gaussian_see)`: switch on rcssserver 19's Gaussian observation noise.
struct GaussianSee {
  friend bool operator==(const GaussianSee&, const GaussianSee&) = default;
};

using PlayerCommand = std::variant<PlayerInit, Reconnect, Bye, Dash, Turn, TurnNeck, Kick, Tackle, Catch,
                                   Move, Say, ChangeView, ChangeFocus, AttentionTo, PointTo, SenseBodyRequest,
                                   ScoreRequest, Done, Ear, Clang, SynchSee, Compression, GaussianSee>;

std::string_view kind_name(const PlayerCommand& c);
/// The body command (dash, turn, kick, tackle, catch, move) a player command is, if it is one.
std::optional<BodyCommand> body_command(const PlayerCommand& c);

/// Parses one player datagram (one or more commands). Errors name the offending token and offset.
Expected<std::vector<PlayerCommand>> parse_player_commands(std::string_view text, int version = 18);
/// The commands as one datagram, e.g. "(dash 100)(turn_neck 30)(done)".
std::string to_string(const std::vector<PlayerCommand>& cmds);
void append(std::string& out, const PlayerCommand& c);

// ---------------------------------------------------------------- online coach and trainer

enum class CoachKind { Online, Trainer };

/// Online coach `(init HELIOS_A (version 18))`; trainer `(init (version 18))`.
struct CoachInit {
  std::optional<std::string> team{};
  std::optional<std::string> version{};  ///< as sent (the trainer accepts "abc" as version 3)
  friend bool operator==(const CoachInit&, const CoachInit&) = default;
};
/// Online coach `(change_player_type 11 6)`; trainer `(change_player_type HELIOS_A 11 6)`.
struct CoachChangePlayerType {
  std::optional<std::string> team{};
  Unum unum = 0;
  int type = 0;
  friend bool operator==(const CoachChangePlayerType&, const CoachChangePlayerType&) = default;
};
/// `(say (freeform "(pt -OD--------)"))`, `(say (info ...))`, trainer `(say "text")`:
/// the argument's exact text (a clang message is kept as its source s-expression).
struct CoachSay {
  std::string content{};
  friend bool operator==(const CoachSay&, const CoachSay&) = default;
};
struct Eye {
  bool on = true;
  friend bool operator==(const Eye&, const Eye&) = default;
};
struct Look {
  friend bool operator==(const Look&, const Look&) = default;
};
struct CheckBall {
  friend bool operator==(const CheckBall&, const CheckBall&) = default;
};
struct TeamNames {
  friend bool operator==(const TeamNames&, const TeamNames&) = default;
};
struct Start {
  friend bool operator==(const Start&, const Start&) = default;
};
struct Recover {
  friend bool operator==(const Recover&, const Recover&) = default;
};
/// `(change_mode play_on)`
struct ChangeMode {
  std::string mode{};
  friend bool operator==(const ChangeMode&, const ChangeMode&) = default;
};
/// `(move (ball) X Y [Dir [VX VY]])` / `(move (player TEAM UNUM) X Y [Body [VX VY]])` [m, deg, global].
struct TrainerMove {
  bool ball = true;
  std::string team{};
  Unum unum = 0;
  double x = 0.0, y = 0.0;
  std::optional<double> dir{};
  std::optional<double> vx{};
  std::optional<double> vy{};
  friend bool operator==(const TrainerMove&, const TrainerMove&) = default;
};

using CoachCommand =
    std::variant<CoachInit, Done, Bye, CoachChangePlayerType, CoachSay, Eye, Ear, Look, CheckBall, TeamNames,
                 Start, Recover, ChangeMode, TrainerMove, Compression, Reconnect>;

std::string_view kind_name(const CoachCommand& c);
Expected<std::vector<CoachCommand>> parse_coach_commands(std::string_view text, CoachKind kind,
                                                         int version = 18);
std::string to_string(const std::vector<CoachCommand>& cmds);
void append(std::string& out, const CoachCommand& c);

}  // namespace unison::protocol
