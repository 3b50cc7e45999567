#pragma once
// The per-player decision log, <dir>/<team>-<unum>.jsonl: the player's world model and decision
// of each decided cycle turned into core/logio's DecisionRecord (the format and its writer live
// there; fields: agent/decision-log.md).

#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/decision/brain.hpp"
#include "unison/logio/decision_record.hpp"
#include "unison/worldmodel/world_model.hpp"

namespace unison {

class DecisionLog {
 public:
  /// Creates the folder if needed and opens <dir>/<team>-<unum>.jsonl for writing.
  static Expected<DecisionLog> open(const std::string& dir, const std::string& team, Unum unum);

  void write(const WorldModel& wm, const Decision& d, std::string_view commands);
  void flush() { writer_.flush(); }
  [[nodiscard]] const std::string& path() const { return writer_.path(); }
  [[nodiscard]] long records() const { return writer_.records(); }

  /// Fills `r` with this cycle's record (its vectors and strings keep their capacity).
  static void fill_record(logio::DecisionRecord& r, const WorldModel& wm, const Decision& d,
                          std::string_view commands);
  /// The record as one JSON line (without '\n'), also used by tests.
  static std::string record(const WorldModel& wm, const Decision& d, std::string_view commands);

 private:
  explicit DecisionLog(logio::DecisionLogWriter writer) : writer_(std::move(writer)) {}
  logio::DecisionLogWriter writer_;
  logio::DecisionRecord scratch_;  ///< reused every cycle: no allocation once warm
};

}  // namespace unison
