#include "unison/logstats/decision_log.hpp"

#include <algorithm>
#include <utility>

#include "record_lines.hpp"

namespace unison::logstats {

const DecisionRecord* DecisionLog::at(Cycle t) const {
  if (t < first) return nullptr;
  const auto i = static_cast<std::size_t>(t - first);
  if (i >= index.size() || index[i] < 0) return nullptr;
  return &records[static_cast<std::size_t>(index[i])];
}

void DecisionLog::build_index() {
  index.clear();
  first = 0;
  if (records.empty()) return;
  Cycle lo = records.front().t, hi = lo;
  for (const auto& r : records) {
    lo = std::min(lo, r.t);
    hi = std::max(hi, r.t);
  }
  first = lo;
  index.assign(static_cast<std::size_t>(hi - lo + 1), -1);
  for (std::size_t i = 0; i < records.size(); ++i)
    index[static_cast<std::size_t>(records[i].t - lo)] = static_cast<std::int32_t>(i);
}

Expected<DecisionRecord> parse_decision_line(std::string_view line, const DecisionReadOptions& options) {
  auto parsed = logio::parse_decision_record(line, options);
  if (!parsed) return unexpected(parsed.error());
  DecisionRecord r;
  static_cast<logio::DecisionRecord&>(r) = std::move(*parsed);
  return r;
}

Expected<DecisionLog> read_decision_log(const std::string& path, const DecisionReadOptions& options) {
  DecisionLog log;
  log.path = path;
  log.team = detail::team_from_log_name(path, {".gz", ".jsonl"});
  const auto lines = detail::read_record_lines(
      path, log,
      [&](std::string_view line) -> std::optional<Expected<DecisionRecord>> {
        return parse_decision_line(line, options);
      },
      [](const DecisionRecord&) { return true; });
  if (!lines) return unexpected(lines.error());
  if (log.records.empty())
    return unexpected(
        "no decision records" +
            (lines->bad > 0 ? " (" + std::to_string(lines->bad) + " bad line(s))" : std::string()),
        path);
  log.build_index();
  return log;
}

}  // namespace unison::logstats
