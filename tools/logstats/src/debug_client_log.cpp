#include "unison/logstats/debug_client_log.hpp"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <optional>
#include <utility>

#include "record_lines.hpp"

namespace unison::logstats {
namespace {

constexpr std::string_view kDebugPrefix = "%% debug [";

/// A left-to-right reader of one line; every read skips the blanks before it.
class Cursor {
 public:
  explicit Cursor(std::string_view s) : s_(s) {}
  void skip_blanks() {
    while (pos_ < s_.size() && s_[pos_] == ' ') ++pos_;
  }
  /// Consumes `lit` (after blanks) if it comes next.
  bool eat(std::string_view lit) {
    skip_blanks();
    if (s_.substr(pos_).starts_with(lit)) {
      pos_ += lit.size();
      return true;
    }
    return false;
  }
  /// Whether `lit` comes next (after blanks), without consuming it.
  bool peek(std::string_view lit) {
    skip_blanks();
    return s_.substr(pos_).starts_with(lit);
  }
  std::optional<double> number() {
    skip_blanks();
    double v = 0;
    const char* b = s_.data() + pos_;
    const auto [end, ec] = std::from_chars(b, s_.data() + s_.size(), v);
    if (ec != std::errc() || !std::isfinite(v)) return std::nullopt;
    pos_ += static_cast<std::size_t>(end - b);
    return v;
  }
  /// An integer without blanks before it (inside "g3r1v2" or "99,0").
  std::optional<long> integer_here() {
    long v = 0;
    const char* b = s_.data() + pos_;
    const auto [end, ec] = std::from_chars(b, s_.data() + s_.size(), v);
    if (ec != std::errc()) return std::nullopt;
    pos_ += static_cast<std::size_t>(end - b);
    return v;
  }
  std::optional<long> integer() {
    skip_blanks();
    return integer_here();
  }
  /// Skips a `(c "...")` comment (its text holds no '"'); false if there is none.
  bool skip_comment() {
    if (!eat("(c \"")) return false;
    const auto q = s_.find('"', pos_);
    if (q == std::string_view::npos) return false;
    pos_ = q + 1;
    return eat(")");
  }

 private:
  std::string_view s_;
  std::size_t pos_ = 0;
};

/// librcsc's team frame -> global frame for a player of the right side (a half turn).
double turn_half(double deg) {
  double d = std::fmod(deg + 180.0, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

}  // namespace

bool is_debug_client_log_name(std::string_view name) {
  if (name.ends_with(".gz")) name.remove_suffix(3);
  if (!name.ends_with(".dcl")) return false;
  name.remove_suffix(4);
  return !name.ends_with("-coach");
}

Expected<DecisionRecord> parse_debug_client_line(std::string_view line) {
  if (!line.starts_with(kDebugPrefix)) return unexpected("not a '%% debug [' line");
  Cursor c(line.substr(kDebugPrefix.size()));
  if (!c.eat("((debug (format-version")) return unexpected("no '((debug (format-version N))' header");
  const auto version = c.integer();
  if (!version) return unexpected("format-version is not an integer");
  // Version 5 added the player type to the self block; older layouts would shift every field.
  if (*version != 5) return unexpected("format-version " + std::to_string(*version) + " (only 5 is read)");
  if (!c.eat("))") || !c.eat("(time")) return unexpected("no '(time T,S)' after the header");
  DecisionRecord r;
  const auto t = c.integer();
  if (!t || *t < 0 || *t > 1000000) return unexpected("time: cycle missing or out of range 0..1000000");
  if (!c.eat(",")) return unexpected("time: no ',' before the stopped count");
  const auto stopped = c.integer_here();
  if (!stopped || *stopped < 0 || !c.eat(")")) return unexpected("time: bad stopped count");
  r.t = static_cast<Cycle>(*t);
  r.stopped = static_cast<int>(*stopped);
  bool right = false;
  if (c.eat("(s ")) {
    if (c.eat("l"))
      r.side = Side::Left;
    else if (c.eat("r"))
      r.side = Side::Right;
    else
      return unexpected("self: side must be l or r");
    const auto unum = c.integer();
    if (!unum || *unum < 1 || *unum > kMaxPlayers) return unexpected("self: unum must be 1..11");
    r.unum = static_cast<Unum>(*unum);
    if (!c.integer()) return unexpected("self: no player type");
    double v[6];  // x y vx vy body neck
    for (double& x : v) {
      const auto n = c.number();
      if (!n) return unexpected("self: expected 6 numbers (x y vx vy body neck)");
      x = *n;
    }
    if (!c.skip_comment() || !c.eat(")")) return unexpected("self: no closing '(c \"...\"))'");
    right = r.side == Side::Right;
    const double sg = right ? -1.0 : 1.0;
    r.self.emplace();
    r.self->x = sg * v[0];
    r.self->y = sg * v[1];
    r.self->vx = sg * v[2];
    r.self->vy = sg * v[3];
    r.self->body = right ? turn_half(v[4]) : v[4];
  }
  if (c.eat("(b ")) {
    double v[4] = {0, 0, 0, 0};
    int given = 0;
    while (given < 4 && !c.peek("(") && !c.peek(")")) {
      const auto n = c.number();
      if (!n) return unexpected("ball: bad number");
      v[given++] = *n;
    }
    if (given != 2 && given != 4) return unexpected("ball: expected x y [vx vy]");
    if (!c.eat("(c \"g")) return unexpected("ball: no '(c \"gGrRvV\")' counters");
    const auto g = c.integer_here();
    const bool r_ok = c.eat("r");
    const auto rc = r_ok ? c.integer_here() : std::nullopt;
    const bool v_ok = rc && c.eat("v");
    const auto vc = v_ok ? c.integer_here() : std::nullopt;
    if (!g || !rc || !vc || !c.eat("\")") || !c.eat(")"))
      return unexpected("ball: bad counters, 'gGrRvV' expected");
    // Which frame: only the self block says which side the player is on. A line with a ball but no
    // self cannot be put in the global frame here; the reader flips it once it knows the side.
    logio::BallRecord b;
    b.x = v[0];
    b.y = v[1];
    b.vx = v[2];
    b.vy = v[3];
    b.age = static_cast<int>(*rc);
    b.vel_age = static_cast<int>(*vc);
    if (right) detail::mirror(b);
    r.ball = b;
    r.ball_vel_known = given == 4;
  }
  return r;
}

Expected<DecisionLog> read_debug_client_log(const std::string& path) {
  DecisionLog log;
  log.path = path;
  log.source = DecisionSource::LibrcscDebugLog;
  log.team = detail::team_from_log_name(path, {".gz", ".dcl"});
  const auto lines = detail::read_record_lines(
      path, log,
      [](std::string_view text) -> std::optional<Expected<DecisionRecord>> {
        if (text.ends_with('\r')) text.remove_suffix(1);
        if (text.empty() || (text.starts_with("%%") && !text.starts_with(kDebugPrefix)))
          return std::nullopt;  // "%% step N"
        return parse_debug_client_line(text);
      },
      [](const DecisionRecord& r) { return r.self.has_value(); });
  if (!lines) return unexpected(lines.error());
  if (log.records.empty() || !lines->named_writer)
    return unexpected(
        std::string(log.records.empty() ? "no librcsc debug records"
                                        : "no librcsc debug record with a self block") +
            (lines->bad > 0 ? " (" + std::to_string(lines->bad) + " bad line(s))" : std::string()),
        path);
  // Lines without a self block: the log's player, and (right side) the ball still in librcsc's frame.
  for (DecisionRecord& r : log.records) {
    if (r.self) continue;
    r.side = log.side;
    r.unum = log.unum;
    if (r.ball && log.side == Side::Right) detail::mirror(*r.ball);
  }
  log.build_index();
  return log;
}

Expected<DecisionLog> read_any_decision_log(const std::string& path) {
  if (is_debug_client_log_name(std::filesystem::path(path).filename().string()))
    return read_debug_client_log(path);
  return read_decision_log(path);
}

}  // namespace unison::logstats
