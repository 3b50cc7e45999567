#pragma once
// The players' decision log (`<team>-<unum>.jsonl`, one JSON object per line and per decision;
// the schema is agent/decision-log.md): its record, the writer the player uses and the reader the
// statistics tools use, so that both sides know the format from one place.
//
// The record holds the log's values, not the agent's types: the player converts its world model
// and decision into it. Numbers are written rounded to 3 decimals (positions 1 mm), so a record
// reads back equal to the one written when its reals already are multiples of 0.001.
//
// A field is only ever added to the schema, so logs of older players lack the newer ones: the
// reader requires `t`, `side` and `unum` (and `x y vx vy body` of `self`, `x y vx vy` of `ball`
// when those are objects); any other missing field takes its default (std::nullopt, 0, "", empty).

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/geom/vec2.hpp"
#include "unison/logio/text_file.hpp"
#include "unison/model/play_mode.hpp"
#include "unison/model/task.hpp"

namespace unison::logio {

/// `self`: the player's estimate of itself [m, m/cycle, deg; global frame].
struct SelfRecord {
  double x = 0, y = 0, vx = 0, vy = 0;
  double body = 0, neck = 0;  ///< [deg] global body direction; neck relative to the body
  double stamina = 0, effort = 0;
  double sigma = 0;  ///< [m] position uncertainty
  Cycle fix = 0;     ///< time of the last successful localization (-1: none yet)
  friend bool operator==(const SelfRecord&, const SelfRecord&) = default;
};

/// `ball`: the player's ball estimate.
struct BallRecord {
  double x = 0, y = 0, vx = 0, vy = 0;
  int age = 0;        ///< [cycles] since this player last saw the ball itself
  int vel_age = 0;    ///< [cycles] since its velocity was last observed (absent: `age`)
  double sigma = 0;   ///< [m] position uncertainty
  double vsigma = 0;  ///< [m/cycle] velocity uncertainty
  int heard_age = 0;  ///< [cycles] since a teammate's say last updated it (the player caps it at 1000)
  bool from_heard = false;
  friend bool operator==(const BallRecord&, const BallRecord&) = default;
};

/// One entry of `players`: another player as this one believes it.
struct PlayerRecord {
  Side side = Side::Neutral;  ///< Neutral: side unknown ("?")
  bool goalie = false;
  double x = 0, y = 0;
  int age = 0;                 ///< [cycles] since last seen or heard
  std::optional<Unum> unum{};  ///< unknown when not seen close enough
  friend bool operator==(const PlayerRecord&, const PlayerRecord&) = default;
};

/// `reach`: intercept cycles (core/sim for the player itself, estimates for the others).
struct ReachRecord {
  std::optional<int> me{}, mate{}, opp{};
  friend bool operator==(const ReachRecord&, const ReachRecord&) = default;
};

/// One entry of `assignment`: what this player believes teammate `unum` does.
struct AssignmentRecord {
  Unum unum = 0;
  std::optional<Task> task{};  ///< nullopt: no task (written ""), or a name this reader does not know
  std::optional<Unum> partner{};
  std::optional<double> cost{};  ///< [cycles] null when not predicted
  std::optional<Vec2> target{};  ///< [m, global]
  friend bool operator==(const AssignmentRecord&, const AssignmentRecord&) = default;
};

/// One line of the decision log, in the order the player writes its fields.
struct DecisionRecord {
  Cycle t = 0;
  std::optional<PlayMode> mode{};
  Side side = Side::Neutral;
  Unum unum = 0;
  std::optional<int> version{};  ///< the protocol version the player speaks
  std::optional<SelfRecord> self{};
  std::optional<BallRecord> ball{};  ///< null when the ball is unknown
  std::vector<PlayerRecord> players{};
  std::string strategy{};  ///< "paper" | "default" | "solo"; empty when not logged
  std::optional<bool> comm{};
  std::string action{};        ///< the skill-level action ("intercept", "pass", ...)
  std::optional<Task> task{};  ///< nullopt: no task (written ""), or a name this reader does not know
  std::optional<Unum> partner{};
  std::optional<Vec2> target{};  ///< [m, global] where the action goes
  std::optional<Unum> receiver{};
  ReachRecord reach{};
  std::optional<std::vector<AssignmentRecord>> assignment{};  ///< paper only
  std::string rule{};                                         ///< written only with an assignment
  std::optional<bool> stuck{};
  std::vector<Unum> dead{};
  std::string commands{};  ///< the datagram sent this cycle
  friend bool operator==(const DecisionRecord&, const DecisionRecord&) = default;
};

/// Appends the record as one JSON line (without '\n') to `out`.
void append_json_line(std::string& out, const DecisionRecord& r);
/// The record as one JSON line (without '\n').
std::string to_json_line(const DecisionRecord& r);

struct DecisionReadOptions {
  bool world = true;  ///< read `self` and `ball` (false: skip them, for task statistics only)
  /// Read `players`, `target`, `reach` and `commands` (most of a line's bytes; no statistics reads
  /// them): false skips them unparsed.
  bool details = true;
};

/// Parses one line. Errors name the field ("field 'stuck' is not a boolean", "no integer field
/// 't'", "not a JSON object: ..."); the caller adds file:line.
Expected<DecisionRecord> parse_decision_record(std::string_view line,
                                               const DecisionReadOptions& options = {});

/// Writes a decision log, plain or gzip. Whole lines are buffered and written in batches, and the
/// file is flushed after each batch, so a player killed at any moment leaves complete lines only.
class DecisionLogWriter {
 public:
  static Expected<DecisionLogWriter> open(const std::string& path,
                                          Compression compression = Compression::None);
  DecisionLogWriter(DecisionLogWriter&&) noexcept = default;
  DecisionLogWriter& operator=(DecisionLogWriter&& o) noexcept;
  ~DecisionLogWriter();

  /// Appends the record's line; writes the batch once it holds kFlushBytes.
  void write(const DecisionRecord& r);
  /// Writes what is buffered and flushes the file (also done by the destructor).
  void flush();
  [[nodiscard]] const std::string& path() const { return file_.path(); }
  [[nodiscard]] long records() const { return records_; }

 private:
  explicit DecisionLogWriter(TextWriter file) : file_(std::move(file)) {}
  static constexpr std::size_t kFlushBytes = 64 * 1024;  ///< [bytes] batch size
  TextWriter file_;
  std::string pending_;  ///< complete lines not yet written
  long records_ = 0;
};

}  // namespace unison::logio
