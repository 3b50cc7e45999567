#pragma once
// The players' decision logs (`<team>-<unum>.jsonl[.gz]`, schema: agent/decision-log.md) as the
// statistics tools read them: per record the cycle, play mode, the paper's task and partner, the
// team assignment this player computed, whether it believed itself stuck, and its world-model
// estimates of itself and the ball.
//
// Fields are optional unless said otherwise (a field is only ever added to the schema, so logs of
// older players simply lack the newer ones): `t`, `side` and `unum` are required; a line without
// them, or that is not a JSON object, is a warning "file:line: message" and is skipped. A file cut
// while being written (the last line without '\n', a player killed mid-write) loses that line only.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/logstats/game.hpp"
#include "unison/model/play_mode.hpp"

namespace unison::logstats {

/// The paper's actions as the decision log names them (`task`); Other = a name this reader does
/// not know (kept so that a newer player's log still reads), None = no `task` field.
enum class Task : std::uint8_t {
  None,
  Go2Ball,
  Shoot2Goal,
  Pass2Player,
  Dribble,
  ClearBall,
  ReceivePass,
  Offer4Pass,
  GoHome,
  GetUnstuck,
  Block,
  Mark,
  Goalie,
  SetPlay,
  Other
};
std::string_view to_string(Task t);
/// "go2ball" -> Go2Ball, ...; an unknown name gives Other.
Task task_from_string(std::string_view s);
/// go2ball, shoot2goal, pass2player, dribble, clear_ball: "going to / handling the ball".
constexpr bool is_ball_handling(Task t) {
  return t == Task::Go2Ball || t == Task::Shoot2Goal || t == Task::Pass2Player || t == Task::Dribble ||
         t == Task::ClearBall;
}

/// One entry of the `assignment` array: what this player believes teammate `unum` does.
struct AssignmentEntry {
  Unum unum = 0;
  Task task = Task::None;
  std::optional<int> partner;
};

struct SelfEstimate {
  double x = 0, y = 0, vx = 0, vy = 0;  ///< [m], [m/cycle], global frame
  double body = 0;                      ///< [deg] global
};
struct BallEstimate {
  double x = 0, y = 0, vx = 0, vy = 0;
  int age = 0;      ///< cycles since the ball was last seen
  int vel_age = 0;  ///< cycles since its velocity was last observed
  /// False when the log gives a position but no velocity (librcsc leaves the velocity out while it
  /// does not trust it): vx, vy are then 0 and mean nothing.
  bool vel_known = true;
};

struct DecisionRecord {
  Cycle t = 0;
  std::optional<PlayMode> mode;
  Side side = Side::Neutral;
  Unum unum = 0;
  Task task = Task::None;
  std::optional<int> partner;
  std::optional<bool> stuck;
  std::optional<bool> comm;
  std::optional<int> version;  ///< protocol version, if the player logs it
  std::string strategy;        ///< empty when not logged
  bool has_assignment = false;
  std::vector<AssignmentEntry> assignment;
  std::vector<int> dead;
  std::optional<SelfEstimate> self;
  std::optional<BallEstimate> ball;
  /// librcsc's stopped-time counter of `(time T,S)` (debug-server logs only): > 0 while the clock
  /// stands still in a stoppage, which the log gives instead of a play mode.
  std::optional<int> stopped;
  std::size_t line = 0;
};

/// Which player wrote the log: ours (`.jsonl`, agent/decision-log.md) or a librcsc team such as
/// helios-base (`.dcl`, its debug-server log; see debug_client_log.hpp).
enum class DecisionSource : std::uint8_t { DecisionLog, LibrcscDebugLog };

struct DecisionLog {
  std::string path;
  DecisionSource source = DecisionSource::DecisionLog;
  std::string team;  ///< from the file name `<team>-<unum>.jsonl`; empty if it does not have that form
  Side side = Side::Neutral;  ///< of the first record
  Unum unum = 0;
  /// In file order; a cycle can have several records (before the kick-off, a player thinks on
  /// every sensation): at(t) gives the last of them, the one the player acted upon.
  std::vector<DecisionRecord> records;
  std::vector<Warning> warnings;
  /// The last record of cycle t, or nullptr.
  [[nodiscard]] const DecisionRecord* at(Cycle t) const;
  /// Index of cycle -> last record (built by read_decision_log).
  std::vector<std::int32_t> index;  ///< index[t - first] = record number or -1
  Cycle first = 0;
  /// Builds `first` and `index` from `records` (the readers call it).
  void build_index();
};

struct DecisionReadOptions {
  bool world = true;  ///< read `self` and `ball` (false: skip them, for task statistics only)
};

/// Reads one decision log (plain or gzip). Errors: the file cannot be opened or holds no valid
/// record ("x.jsonl: no decision records (3 bad lines)"); bad lines are warnings.
Expected<DecisionLog> read_decision_log(const std::string& path, const DecisionReadOptions& options = {});

/// Parses one line into a record (exposed for tests). Error messages name the field.
Expected<DecisionRecord> parse_decision_line(std::string_view line, const DecisionReadOptions& options = {});

}  // namespace unison::logstats
