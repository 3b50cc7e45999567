#pragma once
// The players' decision logs (`<team>-<unum>.jsonl[.gz]`, schema: agent/decision-log.md, read by
// core/logio's parse_decision_record) as the statistics tools use them: per record the cycle, play
// mode, the paper's task and partner, the team assignment this player computed, whether it
// believed itself stuck, and its world-model estimates of itself and the ball. librcsc players'
// debug-server logs (debug_client_log.hpp) read into the same records.
//
// A line without `t`, `side` and `unum`, or that is not a JSON object, is a warning
// "file:line: message" and is skipped. A file cut while being written (the last line without
// '\n', a player killed mid-write) loses that line only.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/logio/decision_record.hpp"
#include "unison/logstats/game.hpp"

namespace unison::logstats {

/// A decision-log record plus what the statistics need to know of its source.
struct DecisionRecord : logio::DecisionRecord {
  /// False when the log gives a ball position but no velocity (librcsc leaves the velocity out
  /// while it does not trust it): ball->vx, vy are then 0 and mean nothing.
  bool ball_vel_known = true;
  /// librcsc's stopped-time counter of `(time T,S)` (debug-server logs only): > 0 while the clock
  /// stands still in a stoppage, which the log gives instead of a play mode.
  std::optional<int> stopped;
  std::size_t line = 0;  ///< 1-based line in its file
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

using DecisionReadOptions = logio::DecisionReadOptions;
/// What the statistics read: everything but `players`, `target`, `reach` and `commands`.
inline constexpr DecisionReadOptions kStatisticsRead{.world = true, .details = false};

/// Reads one decision log (plain or gzip). Errors: the file cannot be opened or holds no valid
/// record ("x.jsonl: no decision records (3 bad lines)"); bad lines are warnings.
Expected<DecisionLog> read_decision_log(const std::string& path,
                                        const DecisionReadOptions& options = kStatisticsRead);

/// Parses one line into a record (exposed for tests). Error messages name the field.
Expected<DecisionRecord> parse_decision_line(std::string_view line,
                                             const DecisionReadOptions& options = kStatisticsRead);

}  // namespace unison::logstats
