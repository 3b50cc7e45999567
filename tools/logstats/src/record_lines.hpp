#pragma once
// What the two per-player log readers (our decision log, librcsc's debug-server log) share: the
// team from the file name, the mirror of librcsc's right-side frame, and the line loop with its
// file:line warnings.

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "unison/logstats/decision_log.hpp"

namespace unison::logstats::detail {

/// `<team>-<unum>` + `exts` (stripped from the end, in order): the team is everything before the
/// last '-'; empty when the name has no such form.
std::string team_from_log_name(const std::string& path, std::initializer_list<std::string_view> exts);

/// The ball seen from the other half: librcsc writes a right-side player's estimates in its own frame.
void mirror(logio::BallRecord& b);

/// A line's parse: a record, an error (the line is bad), or nullopt (a line that carries no record).
using LineParse = std::function<std::optional<Expected<DecisionRecord>>(std::string_view line)>;

struct RecordLines {
  std::size_t bad = 0;        ///< lines that gave an error or named another writer
  bool named_writer = false;  ///< some record named its writer (log.side and log.unum are set)
};

/// Reads every non-empty line of `path` into `log.records` (record.line set). A bad line becomes a
/// warning `path:line: what` ("last line cut off (...)" when the file ends inside it) and is skipped.
/// A record for which `names_writer` holds sets `log.side`/`log.unum` when it is the first, and must
/// name the same writer as the first afterwards (else it is skipped with a warning). A read error of
/// the file itself is a warning too.
Expected<RecordLines> read_record_lines(const std::string& path, DecisionLog& log, const LineParse& parse,
                                        const std::function<bool(const DecisionRecord&)>& names_writer);

}  // namespace unison::logstats::detail
