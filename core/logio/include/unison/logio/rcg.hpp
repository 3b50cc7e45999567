#pragma once
// rcg game logs (text versions 4, 5 and 6): a streaming visitor reader and a writer.
//
// rcssserver 19 writes (fixtures/rcssserver-19/logs):
//   ULG6
//   (server_param (audio_cut_dist 50)(auto_mode 1)...)      one line
//   (player_param (allow_mult_default_type 0)...)           one line
//   (player_type (id 0)(player_speed_max 1.05)...)          x18
//   (playmode 1 kick_off_l)
//   (team 1 HELIOS_A HELIOS_B 0 0)
//   (show 1 ((b) 0 0 0 0) ((l 1) 0 0x9 -49 0 0 0 -179.298 90 (v h 180) (fp 0 0) (s ...) (c ...)) ...)
//   ...
//   (msg 6000 1 "(result 202612130536 HELIOS_A_2-vs-HELIOS_B_2)")
//   (team 6000 HELIOS_A HELIOS_B 2 2)
// Version 6 is text like 5 (not librcsc's JSON); version V's shows are monitor protocol V-1
// without (pm)/(tm) (see unison/protocol/monitor.hpp). Binary versions 1-3 and JSON are refused.

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>

#include "unison/base/expected.hpp"
#include "unison/logio/text_file.hpp"
#include "unison/protocol/monitor.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison::logio {

/// A line that did not parse (lenient reading only).
struct RcgBadLine {
  Error error;            ///< "file:line: show: expected ..."
  std::string_view text;  ///< the raw bad text
  /// rcssserver stopped while writing this record (e.g. SIGINT at the end of a run) and the next
  /// record, typically the result (msg ...), follows on the same line; it is read as a record.
  bool cut_before_record = false;
};

/// Callbacks of read_rcg, in file order; `line` is the 1-based line number. The default of each
/// callback ignores the record. Header records are handed over as their raw line text (the exact
/// bytes, so a copy of a log keeps every parameter as the server printed it) and as parsed by
/// core/protocol; a parse failure there (e.g. a parameter an older server did not have) is passed
/// on, it does not stop the read.
class RcgVisitor {
 public:
  virtual ~RcgVisitor() = default;
  virtual void on_header(int /*version*/) {}
  virtual void on_server_param(std::string_view /*text*/,
                               const Expected<protocol::ServerParamMsg>& /*parsed*/, std::size_t /*line*/) {}
  virtual void on_player_param(std::string_view /*text*/,
                               const Expected<protocol::PlayerParamMsg>& /*parsed*/, std::size_t /*line*/) {}
  virtual void on_player_type(std::string_view /*text*/, const Expected<protocol::PlayerTypeMsg>& /*parsed*/,
                              std::size_t /*line*/) {}
  virtual void on_playmode(const protocol::PlaymodeRecord& /*r*/, std::size_t /*line*/) {}
  virtual void on_team(const protocol::TeamRecord& /*r*/, std::size_t /*line*/) {}
  virtual void on_show(const protocol::ShowRecord& /*r*/, std::size_t /*line*/) {}
  virtual void on_msg(const protocol::MsgRecord& /*r*/, std::size_t /*line*/) {}
  /// A line of a kind this reader does not know (e.g. `(team_graphic_l ...)`).
  virtual void on_other(std::string_view /*text*/, std::size_t /*line*/) {}
  /// Lenient mode only: a line that failed to parse, with the reason.
  virtual void on_bad_line(const RcgBadLine& /*bad*/) {}
};

struct RcgReadOptions {
  /// true: the first bad line ends reading with its error. false: bad lines are reported to
  /// on_bad_line, counted and skipped (a file whose last line is cut still ends with an error).
  bool stop_on_error = true;
};

/// What a read saw: record counts and the last state of the match.
struct RcgSummary {
  int version = 0;
  Compression compression = Compression::None;
  std::size_t lines = 0;
  std::size_t server_params = 0, player_params = 0, player_types = 0;
  std::size_t playmodes = 0, teams = 0, shows = 0, msgs = 0, others = 0, bad_lines = 0;
  Cycle last_time = 0;                            ///< time of the last show
  std::optional<protocol::TeamRecord> last_team;  ///< the final (team ...) line: the score
};

/// Reads a whole rcg, calling `visitor` for each record. Errors name "file:line" and the
/// problem: "not an rcg file (no ULG header)", "binary rcg version 3 is not supported",
/// "show: expected ...", "truncated gzip data (unexpected end of file)", "last line is cut".
Expected<RcgSummary> read_rcg(const std::string& path, RcgVisitor& visitor,
                              const RcgReadOptions& options = {});
Expected<RcgSummary> read_rcg(std::istream& in, const std::string& name, RcgVisitor& visitor,
                              const RcgReadOptions& options = {});
/// Reads from an open LineReader (the other two open one).
Expected<RcgSummary> read_rcg(LineReader& reader, RcgVisitor& visitor, const RcgReadOptions& options = {});

struct RcgWriterOptions {
  int version = 6;  ///< 4, 5 or 6; shows are written in that version's form
  Compression compression = Compression::None;
  int gzip_level = 6;
};

/// Writes an rcg line by line; the header "ULGv" is written by open(). close() (or the
/// destructor) flushes and closes the file, so a finished log is never cut.
class RcgWriter {
 public:
  static Expected<RcgWriter> open(const std::string& path, const RcgWriterOptions& options = {});

  /// Header records, as the raw s-expression text (a trailing newline is not needed).
  Expected<void> write_server_param(std::string_view text) { return write_line(text); }
  Expected<void> write_player_param(std::string_view text) { return write_line(text); }
  Expected<void> write_player_type(std::string_view text) { return write_line(text); }
  Expected<void> write_playmode(const protocol::PlaymodeRecord& r);
  Expected<void> write_team(const protocol::TeamRecord& r);
  /// The show in this log version's form (pm/tm never written; see protocol::ShowFormat).
  Expected<void> write_show(const protocol::ShowRecord& r);
  Expected<void> write_msg(const protocol::MsgRecord& r);
  /// Any other line, verbatim (a newline is added).
  Expected<void> write_line(std::string_view text);
  /// Bytes exactly as given (no newline).
  Expected<void> write_raw(std::string_view bytes) { return out_.write(bytes); }
  Expected<void> flush() { return out_.flush(); }
  Expected<void> close() { return out_.close(); }
  [[nodiscard]] int version() const { return version_; }

 private:
  RcgWriter(TextWriter out, int version) : out_(std::move(out)), version_(version) {}
  TextWriter out_;
  int version_;
  std::string line_;  ///< reused buffer for one serialized line
};

/// An RcgVisitor that copies every record into an RcgWriter (used by converters and tests).
class RcgCopier : public RcgVisitor {
 public:
  explicit RcgCopier(RcgWriter& out) : out_(out) {}
  void on_server_param(std::string_view text, const Expected<protocol::ServerParamMsg>&,
                       std::size_t) override {
    keep(out_.write_server_param(text));
  }
  void on_player_param(std::string_view text, const Expected<protocol::PlayerParamMsg>&,
                       std::size_t) override {
    keep(out_.write_player_param(text));
  }
  void on_player_type(std::string_view text, const Expected<protocol::PlayerTypeMsg>&, std::size_t) override {
    keep(out_.write_player_type(text));
  }
  void on_playmode(const protocol::PlaymodeRecord& r, std::size_t) override { keep(out_.write_playmode(r)); }
  void on_team(const protocol::TeamRecord& r, std::size_t) override { keep(out_.write_team(r)); }
  void on_show(const protocol::ShowRecord& r, std::size_t) override { keep(out_.write_show(r)); }
  void on_msg(const protocol::MsgRecord& r, std::size_t) override { keep(out_.write_msg(r)); }
  void on_other(std::string_view text, std::size_t) override { keep(out_.write_line(text)); }
  /// Bad lines are copied verbatim (lenient reading), so even a damaged log is copied exactly.
  void on_bad_line(const RcgBadLine& bad) override {
    keep(bad.cut_before_record ? out_.write_raw(bad.text) : out_.write_line(bad.text));
  }
  /// The first write error, if any.
  [[nodiscard]] const std::optional<Error>& error() const { return error_; }

 private:
  void keep(const Expected<void>& r) {
    if (!r && !error_) error_ = r.error();
  }
  RcgWriter& out_;
  std::optional<Error> error_;
};

}  // namespace unison::logio
