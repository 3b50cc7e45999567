#include "record_lines.hpp"

#include <filesystem>
#include <utility>

#include "unison/logio/text_file.hpp"

namespace unison::logstats::detail {

std::string team_from_log_name(const std::string& path, std::initializer_list<std::string_view> exts) {
  std::string name = std::filesystem::path(path).filename().string();
  for (const std::string_view ext : exts)
    if (name.ends_with(ext)) name.resize(name.size() - ext.size());
  const auto dash = name.rfind('-');
  return dash != std::string::npos && dash > 0 ? name.substr(0, dash) : std::string();
}

void mirror(logio::BallRecord& b) {
  b.x = -b.x;
  b.y = -b.y;
  b.vx = -b.vx;
  b.vy = -b.vy;
}

Expected<RecordLines> read_record_lines(const std::string& path, DecisionLog& log, const LineParse& parse,
                                        const std::function<bool(const DecisionRecord&)>& names_writer) {
  auto reader = logio::LineReader::open(path);
  if (!reader) return unexpected(reader.error());
  RecordLines out;
  while (auto line = reader->next()) {
    if (line->empty()) continue;
    auto r = parse(*line);
    if (!r) continue;
    const std::string where = path + ":" + std::to_string(reader->line_number());
    if (!*r) {
      ++out.bad;
      const bool cut = !reader->last_line_terminated();
      const std::string& what = r->error().message;
      log.warnings.push_back({where + ": " + (cut ? "last line cut off (" + what + ")" : what)});
      continue;
    }
    DecisionRecord& rec = **r;
    rec.line = reader->line_number();
    if (names_writer(rec)) {
      if (!out.named_writer) {
        out.named_writer = true;
        log.side = rec.side;
        log.unum = rec.unum;
      } else if (rec.side != log.side || rec.unum != log.unum) {
        ++out.bad;
        log.warnings.push_back({where + ": record of " + std::string(1, side_char(rec.side)) + " " +
                                std::to_string(rec.unum) + " in the log of " +
                                std::string(1, side_char(log.side)) + " " + std::to_string(log.unum) +
                                ", skipped"});
        continue;
      }
    }
    log.records.push_back(std::move(rec));
  }
  if (reader->error()) log.warnings.push_back({reader->error()->to_string()});
  return out;
}

}  // namespace unison::logstats::detail
