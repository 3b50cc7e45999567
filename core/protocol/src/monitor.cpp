#include "unison/protocol/monitor.hpp"

#include <charconv>
#include <cstring>

#include "parse_util.hpp"
#include "unison/protocol/number.hpp"
#include "unison/protocol/sexpr.hpp"

namespace unison::protocol {

namespace {

/// A token cursor with the first error remembered, so the grammar below reads as a sequence of
/// expectations (`p.open() && p.keyword("v") && ...`) instead of nested Expected checks.
class Parser {
 public:
  Parser(std::string_view what, std::string_view text) : lex_(text), what_(what) {}

  Token next() { return lex_.next(); }
  Token peek() { return lex_.peek(); }

  bool fail(std::string_view expected, const Token& t) {
    if (!error_)
      error_ = "expected " + std::string(expected) + ", got " + describe(t) + " at offset " +
               std::to_string(t.offset);
    return false;
  }
  bool fail_text(std::string message) {
    if (!error_) error_ = std::move(message);
    return false;
  }
  bool open(std::string_view ctx) {
    std::uint32_t at = 0;
    if (lex_.next_bracket('(', at)) return true;  // shortcut of next() for the common case
    const Token t = next();
    return t.kind == TokenKind::Open || fail("'(' " + std::string(ctx), t);
  }
  bool close(std::string_view ctx) {
    std::uint32_t at = 0;
    if (lex_.next_bracket(')', at)) return true;
    const Token t = next();
    return t.kind == TokenKind::Close || fail("')' " + std::string(ctx), t);
  }
  bool keyword(std::string_view kw) {
    const Token t = next();
    return (t.kind == TokenKind::Atom && t.text.size() == kw.size() &&
            std::memcmp(t.text.data(), kw.data(), kw.size()) == 0) ||
           fail("'" + std::string(kw) + "'", t);
  }
  bool atom(std::string_view& out, std::string_view ctx) {
    const Token t = next();
    if (t.kind != TokenKind::Atom) return fail(ctx, t);
    out = t.text;
    return true;
  }
  bool number(double& out, std::string_view ctx) {
    if (lex_.next_short_number(out)) return true;  // one-pass shortcut, same value as below
    const Token t = next();
    if (t.kind == TokenKind::Atom)
      if (auto v = parse_double(t.text)) {
        out = *v;
        return true;
      }
    return fail("a number for " + std::string(ctx), t);
  }
  bool integer(int& out, std::string_view ctx) {
    if (lex_.next_short_int(out)) return true;  // one-pass shortcut, same value as from_chars
    const Token t = next();
    if (t.kind == TokenKind::Atom) {
      const char* b = t.text.data();
      const char* e = b + t.text.size();
      auto [p, ec] = std::from_chars(b, e, out);
      if (ec == std::errc() && p == e) return true;
    }
    return fail("an integer for " + std::string(ctx), t);
  }
  bool side(Side& out) {
    const Token t = next();
    if (t.kind == TokenKind::Atom && t.text.size() == 1 && (t.text[0] == 'l' || t.text[0] == 'r')) {
      out = t.text[0] == 'l' ? Side::Left : Side::Right;
      return true;
    }
    return fail("side 'l' or 'r'", t);
  }
  bool end() {
    const Token t = next();
    return t.kind == TokenKind::End || fail("end of text", t);
  }

  template <typename T>
  Expected<T> result(T value) {
    if (error_) return unexpected(what_ + ": " + *error_);
    return value;
  }

 private:
  Lexer lex_;
  std::string what_;
  std::optional<std::string> error_;
};

/// "0x9" / "0x20001" / "0" (std::showbase prints no 0x for zero).
std::optional<std::uint32_t> parse_state(std::string_view s) {
  std::uint32_t v = 0;
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
    s.remove_prefix(2);
    base = 16;
  }
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v, base);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

void append_state(std::string& out, std::uint32_t state) {
  if (state == 0) {
    out += '0';
    return;
  }
  char buf[16];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, state, 16);
  (void)ec;
  out += "0x";
  out.append(buf, p);
}

/// The names, scores and optional 4 penalty counts of (tm ...) / (team T ...), up to the ')'.
bool parse_team_body(Parser& p, TeamScores& t) {
  std::string_view l, r;
  if (!(p.atom(l, "the left team name") && p.atom(r, "the right team name") &&
        p.integer(t.score_l, "score_l") && p.integer(t.score_r, "score_r")))
    return false;
  t.left = l;
  t.right = r;
  if (p.peek().kind == TokenKind::Close) return p.close("after the scores");
  TeamScores::Penalties pen;
  if (!(p.integer(pen.score_l, "pen_score_l") && p.integer(pen.miss_l, "pen_miss_l") &&
        p.integer(pen.score_r, "pen_score_r") && p.integer(pen.miss_r, "pen_miss_r")))
    return false;
  t.penalties = pen;
  return p.close("after the penalty counts");
}

void append_team_body(std::string& out, const TeamScores& t) {
  out += ' ';
  out += t.left.empty() ? std::string_view("null") : std::string_view(t.left);
  out += ' ';
  out += t.right.empty() ? std::string_view("null") : std::string_view(t.right);
  out += ' ';
  append_int(out, t.score_l);
  out += ' ';
  append_int(out, t.score_r);
  if (t.penalties) {
    for (int v : {t.penalties->score_l, t.penalties->miss_l, t.penalties->score_r, t.penalties->miss_r}) {
      out += ' ';
      append_int(out, v);
    }
  }
  out += ')';
}

/// After "((l 1)": the rest of one player entry including its closing ')'.
bool parse_player_body(Parser& p, ShowPlayer& pl) {
  std::string_view state_text;
  if (!(p.integer(pl.type, "player type") && p.atom(state_text, "the player state"))) return false;
  if (auto s = parse_state(state_text)) {
    pl.state = *s;
  } else {
    return p.fail_text("bad player state '" + std::string(state_text) + "'");
  }
  if (!(p.number(pl.x, "player x") && p.number(pl.y, "player y") && p.number(pl.vx, "player vx") &&
        p.number(pl.vy, "player vy") && p.number(pl.body, "player body") && p.number(pl.neck, "player neck")))
    return false;
  if (p.peek().kind == TokenKind::Atom) {  // pointing arm target
    ShowPoint pt;
    if (!(p.number(pt.x, "point x") && p.number(pt.y, "point y"))) return false;
    pl.point = pt;
  }
  std::string_view quality;
  if (!(p.open("before (v ...)") && p.keyword("v") && p.atom(quality, "view quality h/l") &&
        p.number(pl.view_width, "view width") && p.close("after the view width")))
    return false;
  if (quality != "h" && quality != "l") return p.fail_text("bad view quality '" + std::string(quality) + "'");
  pl.high_quality = quality == "h";
  if (!p.open("before (s ...)")) return false;
  std::string_view head;
  if (!p.atom(head, "'fp' or 's'")) return false;
  if (head == "fp") {
    ShowFocusPoint fp;
    if (!(p.number(fp.dist, "focus dist") && p.number(fp.dir, "focus dir") && p.close("after (fp ...)") &&
          p.open("before (s ...)") && p.keyword("s")))
      return false;
    pl.focus_point = fp;
  } else if (head != "s") {
    return p.fail_text("expected 's' or 'fp', got '" + std::string(head) + "'");
  }
  if (!(p.number(pl.stamina, "stamina") && p.number(pl.effort, "effort") &&
        p.number(pl.recovery, "recovery")))
    return false;
  if (p.peek().kind == TokenKind::Atom) {
    double cap = 0;
    if (!p.number(cap, "capacity")) return false;
    pl.capacity = cap;
  }
  if (!(p.close("after (s ...)") && p.open("before (c ...)") && p.atom(head, "'f' or 'c'"))) return false;
  if (head == "f") {
    PlayerId f;
    if (!(p.side(f.side) && p.integer(f.unum, "focus unum") && p.close("after (f ...)") &&
          p.open("before (c ...)") && p.keyword("c")))
      return false;
    pl.focus = f;
  } else if (head != "c") {
    return p.fail_text("expected 'f' or 'c', got '" + std::string(head) + "'");
  }
  ShowCounts& c = pl.counts;
  if (!(p.integer(c.kick, "kick count") && p.integer(c.dash, "dash count") &&
        p.integer(c.turn, "turn count") && p.integer(c.catch_, "catch count") &&
        p.integer(c.move, "move count") && p.integer(c.turn_neck, "turn_neck count") &&
        p.integer(c.change_view, "change_view count") && p.integer(c.say, "say count") &&
        p.integer(c.tackle, "tackle count") && p.integer(c.pointto, "pointto count") &&
        p.integer(c.attentionto, "attentionto count")))
    return false;
  if (p.peek().kind == TokenKind::Atom) {
    int cf = 0;
    if (!p.integer(cf, "change_focus count")) return false;
    c.change_focus = cf;
  }
  return p.close("after (c ...)") && p.close("after the player");
}

void append_player(std::string& out, const ShowPlayer& pl, const ShowFormat* format) {
  out += " ((";
  out += side_char(pl.id.side);
  out += ' ';
  append_int(out, pl.id.unum);
  out += ") ";
  append_int(out, pl.type);
  out += ' ';
  append_state(out, pl.state);
  // Runs of numbers are formatted into a local buffer and appended at once (detail::
  // append_numbers): per-piece std::string appends were most of a show's serialization cost.
  detail::append_numbers(out, pl.x, pl.y, pl.vx, pl.vy, pl.body, pl.neck);
  if (pl.point) detail::append_numbers(out, pl.point->x, pl.point->y);
  out += pl.high_quality ? " (v h " : " (v l ";
  append_number(out, pl.view_width);
  out += ')';
  const bool with_fp = format ? format->version >= 5 : pl.focus_point.has_value();
  if (with_fp) {
    const ShowFocusPoint fp = pl.focus_point.value_or(ShowFocusPoint{});
    out += " (fp";
    detail::append_numbers(out, fp.dist, fp.dir);
    out += ')';
  }
  out += " (s";
  detail::append_numbers(out, pl.stamina, pl.effort, pl.recovery);
  const bool with_capacity = format ? format->version >= 4 : pl.capacity.has_value();
  if (with_capacity) detail::append_numbers(out, pl.capacity.value_or(0.0));
  out += ')';
  if (pl.focus) {
    out += " (f ";
    out += side_char(pl.focus->side);
    out += ' ';
    append_int(out, pl.focus->unum);
    out += ')';
  }
  const ShowCounts& c = pl.counts;
  out += " (c";
  detail::append_numbers(out, c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say,
                         c.tackle, c.pointto, c.attentionto);
  const bool with_cf = format ? format->version >= 5 : c.change_focus.has_value();
  if (with_cf) {
    out += ' ';
    append_int(out, c.change_focus.value_or(0));
  }
  out += "))";
}

void append_show_impl(std::string& out, const ShowRecord& s, const ShowFormat* format) {
  out += "(show ";
  append_int(out, s.time);
  const bool with_pm = format ? format->monitor : s.playmode.has_value();
  if (with_pm) {
    out += " (pm ";
    append_int(out, static_cast<int>(s.playmode.value_or(PlayMode::Null)));
    out += ')';
  }
  const bool with_tm = format ? format->monitor : s.teams.has_value();
  if (with_tm) {
    out += " (tm";
    append_team_body(out, s.teams.value_or(TeamScores{}));
  }
  out += " ((b)";
  detail::append_numbers(out, s.ball.x, s.ball.y, s.ball.vx, s.ball.vy);
  out += ')';
  for (const ShowPlayer& pl : s.players) append_player(out, pl, format);
  out += ')';
}

/// Cuts a trailing NUL and line end (monitor datagrams end in NUL, log lines in '\n').
std::string_view trim_end(std::string_view s) {
  s = truncate_at_nul(s);
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
  return s;
}

}  // namespace

// ---------------------------------------------------------------- dispinit

Expected<int> parse_dispinit(std::string_view text) {
  Parser p("dispinit", text);
  int version = 1;
  if (!(p.open("at the start") && p.keyword("dispinit"))) return p.result(version);
  if (p.peek().kind == TokenKind::Close) {
    if (p.close("") && p.end()) return version;
    return p.result(version);
  }
  if (!(p.keyword("version") && p.integer(version, "the version") && p.close("after the version") && p.end()))
    return p.result(version);
  if (version < 1) return unexpected("dispinit: bad version " + std::to_string(version));
  return version;
}

std::string serialize_dispinit(int version) {
  if (version <= 1) return "(dispinit)";
  return "(dispinit version " + std::to_string(version) + ")";
}

// ---------------------------------------------------------------- show

Expected<ShowRecord> parse_show(std::string_view text) {
  Parser p("show", trim_end(text));
  ShowRecord s;
  if (!(p.open("at the start") && p.keyword("show") && p.integer(s.time, "the time")))
    return p.result(std::move(s));
  bool have_ball = false;
  for (;;) {
    Token t = p.next();
    if (t.kind == TokenKind::Close) break;
    if (t.kind != TokenKind::Open) {
      p.fail("'(' or ')'", t);
      return p.result(std::move(s));
    }
    t = p.next();
    if (t.kind == TokenKind::Atom && t.text == "pm") {
      int pm = 0;
      if (!(p.integer(pm, "the play mode index") && p.close("after (pm N"))) return p.result(std::move(s));
      auto mode = play_mode_from_index(pm);
      if (!mode) return unexpected("show: play mode index " + std::to_string(pm) + " out of range");
      s.playmode = *mode;
    } else if (t.kind == TokenKind::Atom && t.text == "tm") {
      TeamScores teams;
      if (!parse_team_body(p, teams)) return p.result(std::move(s));
      s.teams = std::move(teams);
    } else if (t.kind == TokenKind::Open) {
      std::string_view who;
      if (!p.atom(who, "'b', 'l' or 'r'")) return p.result(std::move(s));
      if (who == "b") {
        if (!(p.close("after (b") && p.number(s.ball.x, "ball x") && p.number(s.ball.y, "ball y") &&
              p.number(s.ball.vx, "ball vx") && p.number(s.ball.vy, "ball vy") && p.close("after the ball")))
          return p.result(std::move(s));
        have_ball = true;
      } else if (who == "l" || who == "r") {
        ShowPlayer pl;
        pl.id.side = who == "l" ? Side::Left : Side::Right;
        if (!(p.integer(pl.id.unum, "the uniform number") && p.close("after the uniform number") &&
              parse_player_body(p, pl)))
          return p.result(std::move(s));
        s.players.push_back(std::move(pl));
      } else {
        return unexpected("show: unknown object '" + std::string(who) + "' at offset " +
                          std::to_string(t.offset));
      }
    } else {
      p.fail("'pm', 'tm' or an object", t);
      return p.result(std::move(s));
    }
  }
  if (!p.end()) return p.result(std::move(s));
  if (!have_ball) return unexpected("show: no ball ((b) ...)");
  return s;
}

void append_show(std::string& out, const ShowRecord& show) { append_show_impl(out, show, nullptr); }
void append_show(std::string& out, const ShowRecord& show, const ShowFormat& format) {
  append_show_impl(out, show, &format);
}
std::string serialize_show(const ShowRecord& show) {
  std::string out;
  out.reserve(64 + 150 * show.players.size());
  append_show(out, show);
  return out;
}
std::string serialize_show(const ShowRecord& show, const ShowFormat& format) {
  std::string out;
  out.reserve(64 + 150 * show.players.size());
  append_show(out, show, format);
  return out;
}

// ---------------------------------------------------------------- playmode, team, msg

Expected<PlaymodeRecord> parse_playmode(std::string_view text) {
  Parser p("playmode", trim_end(text));
  PlaymodeRecord r;
  std::string_view name;
  if (!(p.open("at the start") && p.keyword("playmode") && p.integer(r.time, "the time") &&
        p.atom(name, "a play mode name") && p.close("after the play mode") && p.end()))
    return p.result(r);
  auto mode = play_mode_from_string(name);
  if (!mode) return unexpected("playmode: unknown play mode '" + std::string(name) + "'");
  r.mode = *mode;
  return r;
}

std::string serialize_playmode(const PlaymodeRecord& r) {
  std::string out = "(playmode ";
  append_int(out, r.time);
  out += ' ';
  out += to_string(r.mode);
  out += ')';
  return out;
}

Expected<TeamRecord> parse_team(std::string_view text) {
  Parser p("team", trim_end(text));
  TeamRecord r;
  if (!(p.open("at the start") && p.keyword("team") && p.integer(r.time, "the time") &&
        parse_team_body(p, r.teams) && p.end()))
    return p.result(r);
  return r;
}

std::string serialize_team(const TeamRecord& r) {
  std::string out = "(team ";
  append_int(out, r.time);
  append_team_body(out, r.teams);
  return out;
}

Expected<MsgRecord> parse_msg(std::string_view text) {
  // Not tokenized: the quoted text is raw and may contain quotes and parentheses of its own.
  const std::string_view line = trim_end(text);
  Parser p("msg", line);
  MsgRecord r;
  if (!(p.open("at the start") && p.keyword("msg") && p.integer(r.time, "the time") &&
        p.integer(r.board, "the board")))
    return p.result(r);
  const std::size_t first = line.find('"');
  const std::size_t last = line.rfind('"');
  if (first == std::string_view::npos || last == first) return unexpected("msg: no quoted text");
  std::string_view rest = line.substr(last + 1);
  while (!rest.empty() && rest.front() == ' ') rest.remove_prefix(1);
  if (rest != ")")
    return unexpected("msg: expected ')' after the quoted text at offset " + std::to_string(last + 1));
  r.text = line.substr(first + 1, last - first - 1);
  return r;
}

std::string serialize_msg(const MsgRecord& r) {
  std::string out = "(msg ";
  append_int(out, r.time);
  out += ' ';
  append_int(out, r.board);
  out += " \"";
  out += r.text;
  out += "\")";
  return out;
}

}  // namespace unison::protocol
