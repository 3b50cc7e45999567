#include "unison/logio/rcg.hpp"

#include <fstream>

namespace unison::logio {

namespace {

/// The version from the first line ("ULG6"), or an error for foreign and unsupported files.
Expected<int> header_version(std::string_view first) {
  if (first.size() >= 4 && first.substr(0, 3) == "ULG") {
    const char v = first[3];
    if (v >= '4' && v <= '6' && (first.size() == 4 || (first.size() == 5 && first[4] == '\r')))
      return v - '0';
    if (v >= 1 && v <= 3)
      return unexpected("binary rcg version " + std::to_string(int(v)) + " is not supported");
    return unexpected("unsupported rcg header '" + std::string(first.substr(0, 8)) + "'");
  }
  if (!first.empty() && first.front() == '[')
    return unexpected("JSON rcg (librcsc's format) is not supported; rcssserver writes text ULG6");
  return unexpected("not an rcg file (no ULG header)");
}

bool starts_with(std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; }

bool is_msg(std::string_view text) { return protocol::parse_msg(text).has_value(); }

}  // namespace

Expected<RcgSummary> read_rcg(LineReader& reader, RcgVisitor& visitor, const RcgReadOptions& options) {
  RcgSummary sum;
  sum.compression = reader.compression();
  auto where = [&] { return reader.name() + ":" + std::to_string(reader.line_number()); };

  auto first = reader.next();
  if (!first) {
    if (reader.error()) return unexpected(*reader.error());
    return unexpected("empty file, expected an rcg header", reader.name() + ":1");
  }
  auto version = header_version(*first);
  if (!version) return unexpected(version.error().message, where());
  sum.version = *version;
  sum.lines = 1;
  visitor.on_header(sum.version);

  // One record; on failure the error (without its position).
  auto handle = [&](std::string_view text) -> std::optional<Error> {
    const std::size_t at = reader.line_number();
    // Dispatch on the head; the most frequent kind first.
    if (starts_with(text, "(show ")) {
      auto r = protocol::parse_show(text);
      if (!r) return r.error();
      ++sum.shows;
      sum.last_time = r->time;
      visitor.on_show(*r, at);
    } else if (starts_with(text, "(playmode ")) {
      auto r = protocol::parse_playmode(text);
      if (!r) return r.error();
      ++sum.playmodes;
      visitor.on_playmode(*r, at);
    } else if (starts_with(text, "(team ")) {
      auto r = protocol::parse_team(text);
      if (!r) return r.error();
      ++sum.teams;
      sum.last_team = *r;
      visitor.on_team(*r, at);
    } else if (starts_with(text, "(msg ")) {
      auto r = protocol::parse_msg(text);
      if (!r) return r.error();
      ++sum.msgs;
      visitor.on_msg(*r, at);
    } else if (starts_with(text, "(player_type ")) {
      ++sum.player_types;
      visitor.on_player_type(text, protocol::parse_player_type(text), at);
    } else if (starts_with(text, "(server_param ")) {
      ++sum.server_params;
      visitor.on_server_param(text, protocol::parse_server_param(text), at);
    } else if (starts_with(text, "(player_param ")) {
      ++sum.player_params;
      visitor.on_player_param(text, protocol::parse_player_param(text), at);
    } else if (text.front() == '(') {
      ++sum.others;
      visitor.on_other(text, at);
    } else {
      return Error{"bad line: expected '(' at the start, got '" + std::string(text.substr(0, 20)) + "'"};
    }
    return std::nullopt;
  };

  while (auto line = reader.next()) {
    ++sum.lines;
    std::string_view text = *line;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    if (text.empty()) continue;
    std::optional<Error> bad = handle(text);
    if (!bad) continue;
    bad->where = where();
    if (!reader.last_line_terminated()) {
      // A line without its newline at the end of the file: the writer was cut off.
      bad->message = "last line is cut (truncated file): " + bad->message;
      return unexpected(*bad);
    }
    // rcssserver 19 stopping on SIGINT can leave a show cut mid-line with the result
    // "(msg T 1 \"(result ...)\")" appended to it (fixtures golden/referee goal_r.rcg line 120).
    const std::size_t msg_at = text.find("(msg ", 1);
    const bool cut = msg_at != std::string_view::npos && is_msg(text.substr(msg_at));
    if (cut)
      bad->message = "record cut off mid-line (the server stopped while writing it), a (msg ...) follows: " +
                     bad->message;
    if (options.stop_on_error) return unexpected(*bad);
    ++sum.bad_lines;
    visitor.on_bad_line(RcgBadLine{*bad, cut ? text.substr(0, msg_at) : text, cut});
    if (cut) {
      if (auto second = handle(text.substr(msg_at))) {
        second->where = where();
        return unexpected(*second);  // cannot happen: checked above
      }
    }
  }
  if (reader.error()) return unexpected(*reader.error());
  return sum;
}

Expected<RcgSummary> read_rcg(const std::string& path, RcgVisitor& visitor, const RcgReadOptions& options) {
  auto reader = LineReader::open(path);
  if (!reader) return unexpected(reader.error());
  return read_rcg(*reader, visitor, options);
}

Expected<RcgSummary> read_rcg(std::istream& in, const std::string& name, RcgVisitor& visitor,
                              const RcgReadOptions& options) {
  LineReader reader = LineReader::from_stream(in, name);
  return read_rcg(reader, visitor, options);
}

// ------------------------------------------------------------------ writer

Expected<RcgWriter> RcgWriter::open(const std::string& path, const RcgWriterOptions& options) {
  if (options.version < 4 || options.version > 6)
    return unexpected("rcg version " + std::to_string(options.version) + " cannot be written (4, 5 or 6)");
  auto out = TextWriter::open(path, options.compression, options.gzip_level);
  if (!out) return unexpected(out.error());
  RcgWriter w(std::move(out).value(), options.version);
  auto h = w.write_line("ULG" + std::to_string(options.version));
  if (!h) return unexpected(h.error());
  return w;
}

Expected<void> RcgWriter::write_line(std::string_view text) {
  line_.assign(text);
  line_ += '\n';
  return out_.write(line_);
}

Expected<void> RcgWriter::write_playmode(const protocol::PlaymodeRecord& r) {
  return write_line(protocol::serialize_playmode(r));
}

Expected<void> RcgWriter::write_team(const protocol::TeamRecord& r) {
  return write_line(protocol::serialize_team(r));
}

Expected<void> RcgWriter::write_show(const protocol::ShowRecord& r) {
  line_.clear();
  protocol::append_show(line_, r, protocol::ShowFormat{version_ - 1, false});
  line_ += '\n';
  return out_.write(line_);
}

Expected<void> RcgWriter::write_msg(const protocol::MsgRecord& r) {
  return write_line(protocol::serialize_msg(r));
}

}  // namespace unison::logio
