#include "unison/logio/rcl.hpp"

#include <charconv>

namespace unison::logio {

namespace {

/// "12,0\t" at the start: the record's time, stime and the offset after the tab.
struct Prefix {
  Cycle time = 0;
  int stime = 0;
  std::size_t body = 0;
};

std::optional<Prefix> parse_prefix(std::string_view s) {
  Prefix p;
  const char* b = s.data();
  const char* e = b + s.size();
  auto [c1, ec1] = std::from_chars(b, e, p.time);
  if (ec1 != std::errc() || c1 == e || *c1 != ',' || c1 == b) return std::nullopt;
  auto [c2, ec2] = std::from_chars(c1 + 1, e, p.stime);
  if (ec2 != std::errc() || c2 == e || *c2 != '\t' || c2 == c1 + 1) return std::nullopt;
  p.body = static_cast<std::size_t>(c2 + 1 - b);
  return p;
}

void classify(RclRecord& r, std::string_view body) {
  const bool recv = body.substr(0, 5) == "Recv ";
  const bool send = body.substr(0, 5) == "Send ";
  if (recv || send) {
    // Team names never contain a space (rcssserver's init scanset), so "<who>:" runs up to the
    // first space; the name itself may contain ':' and '_' ("A.b/c:<=>?@[]^_1:").
    const std::string_view rest = body.substr(5);
    const std::size_t sp = rest.find(' ');
    const std::string_view who = rest.substr(0, sp);
    if (who.size() >= 2 && who.back() == ':') {
      const std::string_view name = who.substr(0, who.size() - 1);
      const std::string_view message =
          sp == std::string_view::npos ? std::string_view{} : rest.substr(sp + 1);
      const std::size_t us = name.rfind('_');
      bool ok = false;
      if (name == "Coach") {
        r.sender = RclSender::Trainer;
        ok = true;
      } else if (us != std::string_view::npos && us > 0) {
        const std::string_view tail = name.substr(us + 1);
        if (tail == "Coach") {
          r.sender = RclSender::OnlineCoach;
          r.team = name.substr(0, us);
          ok = true;
        } else {
          Unum u = 0;
          auto [p, ec] = std::from_chars(tail.data(), tail.data() + tail.size(), u);
          if (ec == std::errc() && p == tail.data() + tail.size() && !tail.empty()) {
            r.sender = RclSender::Player;
            r.team = name.substr(0, us);
            r.unum = u;
            ok = true;
          }
        }
      }
      // Only take it apart when it re-serializes to the same bytes (exactly one space after ':').
      if (ok && sp != std::string_view::npos) {
        r.kind = recv ? RclKind::Recv : RclKind::Send;
        r.message = message;
        return;
      }
      r.sender = RclSender::None;
      r.team.clear();
      r.unum = 0;
    }
  }
  if (body.size() >= 10 && body.substr(0, 9) == "(referee " && body.back() == ')') {
    r.kind = RclKind::Referee;
    r.message = body.substr(9, body.size() - 10);
    return;
  }
  r.kind = RclKind::Other;
  r.message = body;
}

}  // namespace

std::string rcl_body(const RclRecord& r) {
  switch (r.kind) {
    case RclKind::Recv:
    case RclKind::Send: {
      std::string s = r.kind == RclKind::Recv ? "Recv " : "Send ";
      if (r.sender == RclSender::Trainer) {
        s += "Coach";
      } else if (r.sender == RclSender::OnlineCoach) {
        s += r.team + "_Coach";
      } else {
        s += r.team + "_" + std::to_string(r.unum);
      }
      s += ": ";
      s += r.message;
      return s;
    }
    case RclKind::Referee: return "(referee " + r.message + ")";
    case RclKind::Other: break;
  }
  return r.message;
}

std::string serialize_rcl(const RclRecord& r) {
  return std::to_string(r.time) + "," + std::to_string(r.stime) + "\t" + rcl_body(r);
}

Expected<RclRecord> parse_rcl(std::string_view text) {
  auto p = parse_prefix(text);
  if (!p)
    return unexpected("not an rcl record (expected 'time,stime<TAB>'): '" + std::string(text.substr(0, 30)) +
                      "'");
  RclRecord r;
  r.time = p->time;
  r.stime = p->stime;
  classify(r, text.substr(p->body));
  return r;
}

Expected<RclSummary> read_rcl(LineReader& reader, RclVisitor& visitor) {
  RclSummary sum;
  sum.compression = reader.compression();
  std::string pending;  // the current record's text, continuation lines joined
  std::size_t pending_line = 0;
  auto emit = [&] {
    if (pending_line == 0) return;
    auto r = parse_rcl(pending);  // cannot fail: pending starts with a checked prefix
    if (!r) return;
    ++sum.records;
    sum.last_time = r->time;
    switch (r->kind) {
      case RclKind::Recv: ++sum.recv; break;
      case RclKind::Send: ++sum.send; break;
      case RclKind::Referee: ++sum.referee; break;
      case RclKind::Other: ++sum.other; break;
    }
    if (r->sender == RclSender::Player) ++sum.from_players;
    if (r->sender == RclSender::OnlineCoach) ++sum.from_online_coaches;
    if (r->sender == RclSender::Trainer) ++sum.from_trainer;
    visitor.on_record(*r, pending_line);
  };
  while (auto line = reader.next()) {
    ++sum.lines;
    if (parse_prefix(*line)) {
      emit();
      pending.assign(*line);
      pending_line = reader.line_number();
    } else if (pending_line == 0) {
      return unexpected("not an rcl file (expected 'time,stime<TAB>' at the start)",
                        reader.name() + ":" + std::to_string(reader.line_number()));
    } else {
      ++sum.continuation_lines;
      pending += '\n';
      pending.append(*line);
    }
  }
  if (reader.error()) return unexpected(*reader.error());
  sum.last_line_cut = sum.lines > 0 && !reader.last_line_terminated();
  emit();
  return sum;
}

Expected<RclSummary> read_rcl(const std::string& path, RclVisitor& visitor) {
  auto reader = LineReader::open(path);
  if (!reader) return unexpected(reader.error());
  return read_rcl(*reader, visitor);
}

Expected<RclSummary> read_rcl(std::istream& in, const std::string& name, RclVisitor& visitor) {
  LineReader reader = LineReader::from_stream(in, name);
  return read_rcl(reader, visitor);
}

Expected<RclWriter> RclWriter::open(const std::string& path, Compression compression, int gzip_level) {
  auto out = TextWriter::open(path, compression, gzip_level);
  if (!out) return unexpected(out.error());
  return RclWriter(std::move(out).value());
}

Expected<void> RclWriter::write(const RclRecord& r) {
  line_ = serialize_rcl(r);
  line_ += '\n';
  return out_.write(line_);
}

}  // namespace unison::logio
