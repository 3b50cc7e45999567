#pragma once
// rcl text logs (rcssserver's text_logging): one record per client message or referee decision,
// each prefixed "time,stoppage_time<TAB>" (rcssserver logger.cpp). Forms seen from rcssserver 19:
//   0,26	Recv HELIOS_A_1: (init HELIOS_A (version 18) (goalie))    player (team_unum)
//   0,49	Recv HELIOS_A_Coach: (init HELIOS_A (version 18))         online coach
//   12,0	Recv Coach: (move (ball) 0 0)                             trainer (offline coach)
//   254,0	(referee goal_l_1)                                        referee
// A message may contain newlines (the server logs the datagram raw), so a line that does not
// start with "N,N<TAB>" continues the previous record; the reader joins it back with '\n'.

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/logio/text_file.hpp"

namespace unison::logio {

enum class RclKind {
  Recv,     ///< "Recv <who>: <message>": a message the server received
  Send,     ///< "Send <who>: <message>": a message the server sent (when logged)
  Referee,  ///< "(referee <message>)"
  Other,    ///< any other text the server logged
};

enum class RclSender { None, Player, OnlineCoach, Trainer };

struct RclRecord {
  Cycle time = 0;
  int stime = 0;  ///< stoppage time counter (cycles the clock stood still at `time`)
  RclKind kind = RclKind::Other;
  RclSender sender = RclSender::None;
  std::string team;  ///< Player / OnlineCoach: the team name (may itself contain '_')
  Unum unum = 0;     ///< Player only
  /// Recv/Send: the message after "<who>: "; Referee: the text inside "(referee ...)"; Other: the
  /// whole text after the tab. Newlines of multi-line messages are kept.
  std::string message;
  friend bool operator==(const RclRecord&, const RclRecord&) = default;
};

/// "Recv HELIOS_A_1: (dash 100)" etc. (without "time,stime<TAB>").
std::string rcl_body(const RclRecord& r);
/// The complete record text "time,stime<TAB>body" without a final newline.
std::string serialize_rcl(const RclRecord& r);
/// Parses one record's text (the "time,stime<TAB>..." line, continuation lines already joined).
Expected<RclRecord> parse_rcl(std::string_view text);

class RclVisitor {
 public:
  virtual ~RclVisitor() = default;
  /// `line` is the record's first line.
  virtual void on_record(const RclRecord& record, std::size_t line) = 0;
};

struct RclSummary {
  Compression compression = Compression::None;
  std::size_t lines = 0, records = 0, continuation_lines = 0;
  std::size_t recv = 0, send = 0, referee = 0, other = 0;
  std::size_t from_players = 0, from_online_coaches = 0, from_trainer = 0;
  Cycle last_time = 0;
  /// The file's last line had no newline: the server stopped while writing it (rcssserver 19
  /// crashing on an oversized datagram leaves such a file, fixtures golden/errors E3a).
  bool last_line_cut = false;
};

/// Reads a whole rcl. Errors name "file:line": "not an rcl file (expected 'time,stime<TAB>')",
/// "truncated gzip data (unexpected end of file)".
Expected<RclSummary> read_rcl(const std::string& path, RclVisitor& visitor);
Expected<RclSummary> read_rcl(std::istream& in, const std::string& name, RclVisitor& visitor);
Expected<RclSummary> read_rcl(LineReader& reader, RclVisitor& visitor);

/// Writes rcl records; close() or the destructor flushes and closes.
class RclWriter {
 public:
  static Expected<RclWriter> open(const std::string& path, Compression compression = Compression::None,
                                  int gzip_level = 6);
  Expected<void> write(const RclRecord& r);
  Expected<void> flush() { return out_.flush(); }
  Expected<void> close() { return out_.close(); }

 private:
  explicit RclWriter(TextWriter out) : out_(std::move(out)) {}
  TextWriter out_;
  std::string line_;
};

}  // namespace unison::logio
