#include "unison/protocol/client_messages.hpp"

#include <type_traits>

#include "parse_util.hpp"
#include "unison/protocol/server_messages.hpp"

namespace unison::protocol {

using detail::append_quoted;
using detail::append_str;
using detail::end_of;
using detail::expected_at;
using detail::num;

namespace {

void sp(std::string& out, double v) {
  out += ' ';
  append_number(out, v);
}

/// Checks that a command has no argument after `last` (an invalid SExpr = nothing consumed yet).
Expected<void> no_more(const SExpr& after) {
  if (after.valid()) return expected_at(after, "')'");
  return {};
}

Expected<double> need_num(const SExpr& e, const SExpr& cmd, std::string_view what) {
  double v = 0;
  if (!num(e, v)) return expected_at(e, what, end_of(cmd));
  return v;
}

#define UNISON_TRY(lhs, expr)                                 \
  do {                                                        \
    auto unison_tmp_ = (expr);                                \
    if (!unison_tmp_) return unexpected(unison_tmp_.error()); \
    lhs = *unison_tmp_;                                       \
  } while (false)
#define UNISON_CHECK(expr)                                    \
  do {                                                        \
    auto unison_tmp_ = (expr);                                \
    if (!unison_tmp_) return unexpected(unison_tmp_.error()); \
  } while (false)

// (version 18)
Expected<SExpr> version_list(const SExpr& e) {
  if (e.head() != "version" || e.size() != 2 || e[1].is_list()) return expected_at(e, "(version N)");
  return e[1];
}

// (ear (off opp)) | (ear (on our complete)) | (ear on)
Expected<Ear> parse_ear(const SExpr& cmd) {
  Ear e;
  SExpr a = cmd[1];
  SExpr onoff = a;
  SExpr rest;
  if (a.valid() && a.is_list()) {
    e.parenthesized = true;
    onoff = a.first();
    rest = onoff.next();
  } else {
    e.parenthesized = false;
  }
  if (onoff.is("on"))
    e.on = true;
  else if (onoff.is("off"))
    e.on = false;
  else
    return expected_at(onoff, "on or off", end_of(cmd));
  if (rest.valid()) {
    if (rest.is("partial") || rest.is("complete")) {
      e.mode = std::string(rest.text());
    } else if (rest.is_atom()) {
      e.team = std::string(rest.text());
      rest = rest.next();
      if (rest.valid()) {
        if (!rest.is("partial") && !rest.is("complete")) return expected_at(rest, "partial or complete");
        e.mode = std::string(rest.text());
      }
    } else {
      return expected_at(rest, "a team or partial/complete");
    }
    if (rest.valid() && rest.next().valid()) return expected_at(rest.next(), "')'");
  }
  UNISON_CHECK(no_more(cmd[2]));
  return e;
}

void append_ear(std::string& out, const Ear& e) {
  out += "(ear ";
  if (e.parenthesized) out += '(';
  out += e.on ? "on" : "off";
  if (e.team) out += ' ', append_str(out, *e.team);
  if (e.mode) out += ' ', append_str(out, *e.mode);
  if (e.parenthesized) out += ')';
  out += ')';
}

// ---------------------------------------------------------------- player

Expected<PlayerCommand> parse_player_command(const SExpr& cmd, int version) {
  (void)version;  // v15-v19 share the command grammar (bipedal dash is accepted for all versions)
  const std::string_view h = cmd.head();
  SExpr a1 = cmd[1];
  SExpr a2 = a1.next();
  if (h == "dash") {
    // (dash Power [Dir]) | (dash (l P D) [(r P D)]) | (dash (r P D) (l P D))
    Dash d;
    if (a1.valid() && a1.is_list()) {
      for (SExpr leg = a1; leg.valid(); leg = leg.next()) {
        if (!leg.is_list() || (leg.head() != "l" && leg.head() != "r") || leg.size() != 3) {
          return expected_at(leg, "(l Power Dir) or (r Power Dir)");
        }
        LegDash ld;
        UNISON_TRY(ld.power, need_num(leg[1], leg, "a power"));
        UNISON_TRY(ld.dir, need_num(leg[2], leg, "a direction"));
        auto& slot = leg.head() == "l" ? d.left : d.right;
        if (slot) return expected_at(leg, "one dash per leg");
        slot = ld;
      }
      return PlayerCommand{d};
    }
    UNISON_TRY(d.power, need_num(a1, cmd, "a power"));
    if (a2.valid()) {
      UNISON_TRY(d.dir, need_num(a2, cmd, "a direction"));
      UNISON_CHECK(no_more(a2.next()));
    }
    return PlayerCommand{d};
  }
  if (h == "turn" || h == "turn_neck" || h == "catch") {
    double v = 0;
    UNISON_TRY(v, need_num(a1, cmd, h == "catch" ? "a direction" : "a moment"));
    UNISON_CHECK(no_more(a2));
    if (h == "turn") return PlayerCommand{Turn{v}};
    if (h == "turn_neck") return PlayerCommand{TurnNeck{v}};
    return PlayerCommand{Catch{v}};
  }
  if (h == "kick") {
    Kick k;
    UNISON_TRY(k.power, need_num(a1, cmd, "a power"));
    UNISON_TRY(k.dir, need_num(a2, cmd, "a direction"));
    UNISON_CHECK(no_more(a2.next()));
    return PlayerCommand{k};
  }
  if (h == "tackle") {
    Tackle t;
    UNISON_TRY(t.power_or_angle, need_num(a1, cmd, "a power or angle"));
    if (a2.valid()) {
      if (a2.is("on") || a2.is("true"))
        t.foul = true;
      else if (a2.is("off") || a2.is("false"))
        t.foul = false;
      else
        return expected_at(a2, "on, off, true or false");
      UNISON_CHECK(no_more(a2.next()));
    }
    return PlayerCommand{t};
  }
  if (h == "move") {
    Move m;
    if (a1.valid() && a1.is_list()) {  // (move (X Y))
      UNISON_TRY(m.x, need_num(a1[0], a1, "x"));
      UNISON_TRY(m.y, need_num(a1[1], a1, "y"));
      UNISON_CHECK(no_more(a1[2]));
      UNISON_CHECK(no_more(a2));
      return PlayerCommand{m};
    }
    UNISON_TRY(m.x, need_num(a1, cmd, "x"));
    UNISON_TRY(m.y, need_num(a2, cmd, "y"));
    UNISON_CHECK(no_more(a2.next()));
    return PlayerCommand{m};
  }
  if (h == "say") {
    if (!a1.valid() || a1.is_list()) return expected_at(a1, "a message", end_of(cmd));
    UNISON_CHECK(no_more(a2));
    return PlayerCommand{Say{std::string(a1.text()), a1.is_string()}};
  }
  if (h == "change_view") {
    ChangeView cv;
    auto w = parse_view_width(a1.valid() && a1.is_atom() ? a1.text() : "");
    if (!w) return expected_at(a1, "narrow, normal or wide", end_of(cmd));
    cv.width = *w;
    if (a2.valid()) {
      auto q = parse_view_quality(a2.is_atom() ? a2.text() : "");
      if (!q) return expected_at(a2, "high or low");
      cv.quality = *q;
      UNISON_CHECK(no_more(a2.next()));
    }
    return PlayerCommand{cv};
  }
  if (h == "change_focus") {
    ChangeFocus f;
    UNISON_TRY(f.dist, need_num(a1, cmd, "a distance moment"));
    UNISON_TRY(f.dir, need_num(a2, cmd, "a direction moment"));
    UNISON_CHECK(no_more(a2.next()));
    return PlayerCommand{f};
  }
  if (h == "attentionto") {
    AttentionTo at;
    if (a1.is("off")) {
      UNISON_CHECK(no_more(a2));
      return PlayerCommand{at};
    }
    if (!a1.valid() || !a1.is_atom())
      return expected_at(a1, "our, opp, l, r, a team name or off", end_of(cmd));
    at.team = std::string(a1.text());
    int u = 0;
    if (!num(a2, u)) return expected_at(a2, "a uniform number", end_of(cmd));
    at.unum = u;
    UNISON_CHECK(no_more(a2.next()));
    return PlayerCommand{at};
  }
  if (h == "pointto") {
    PointTo p;
    if (a1.is("off")) {
      UNISON_CHECK(no_more(a2));
      return PlayerCommand{p};
    }
    UNISON_TRY(p.dist, need_num(a1, cmd, "a distance or off"));
    UNISON_TRY(p.dir, need_num(a2, cmd, "a direction"));
    UNISON_CHECK(no_more(a2.next()));
    return PlayerCommand{p};
  }
  if (h == "init") {
    // (init TEAM [(version V)] [(goalie)])
    PlayerInit in;
    if (!a1.valid() || !a1.is_atom()) return expected_at(a1, "a team name", end_of(cmd));
    in.team = std::string(a1.text());
    for (SExpr c = a2; c.valid(); c = c.next()) {
      if (c.head() == "version") {
        SExpr v;
        UNISON_TRY(v, version_list(c));
        double d = 0;
        if (!num(v, d)) return expected_at(v, "a version number");
        in.version = d;
      } else if (c.head() == "goalie" && c.size() == 1) {
        in.goalie = true;
      } else {
        return expected_at(c, "(version N) or (goalie)");
      }
    }
    return PlayerCommand{std::move(in)};
  }
  if (h == "reconnect") {
    Reconnect r;
    if (!a1.valid() || !a1.is_atom()) return expected_at(a1, "a team name", end_of(cmd));
    r.team = std::string(a1.text());
    if (a2.valid()) {
      int u = 0;
      if (!num(a2, u)) return expected_at(a2, "a uniform number");
      r.unum = u;
      UNISON_CHECK(no_more(a2.next()));
    }
    return PlayerCommand{std::move(r)};
  }
  if (h == "ear") {
    Ear e;
    UNISON_TRY(e, parse_ear(cmd));
    return PlayerCommand{std::move(e)};
  }
  if (h == "clang") {
    // (clang (ver 7 8))
    if (a1.head() != "ver" || a1.size() != 3) return expected_at(a1, "(ver Min Max)", end_of(cmd));
    Clang c;
    if (!num(a1[1], c.min)) return expected_at(a1[1], "the minimum version");
    if (!num(a1[2], c.max)) return expected_at(a1[2], "the maximum version");
    UNISON_CHECK(no_more(a2));
    return PlayerCommand{c};
  }
  if (h == "compression") {
    Compression c;
    if (!num(a1, c.level)) return expected_at(a1, "a compression level", end_of(cmd));
    UNISON_CHECK(no_more(a2));
    return PlayerCommand{c};
  }
  // Commands without arguments.
  std::optional<PlayerCommand> bare;
  if (h == "bye")
    bare = Bye{};
  else if (h == "done")
    bare = Done{};
  else if (h == "sense_body")
    bare = SenseBodyRequest{};
  else if (h == "score")
    bare = ScoreRequest{};
  else if (h == "synch_see")
    bare = SynchSee{};
  else if (h == "gaussian_see")
    bare = GaussianSee{};
  if (bare) {
    UNISON_CHECK(no_more(a1));
    return *bare;
  }
  if (h.empty()) return expected_at(cmd.first(), "a command name", cmd.offset() + 1);
  return unexpected("unknown command '" + std::string(h) + "' at offset " +
                    std::to_string(cmd.first().offset()));
}

// ---------------------------------------------------------------- coach / trainer

Expected<CoachCommand> parse_coach_command(const SExpr& cmd, CoachKind kind, int version) {
  (void)version;
  const std::string_view h = cmd.head();
  SExpr a1 = cmd[1];
  SExpr a2 = a1.next();
  if (h == "init") {
    // online coach (init TEAM (version 18)); trainer (init (version 18))
    CoachInit in;
    SExpr c = a1;
    if (c.valid() && c.is_atom()) {
      in.team = std::string(c.text());
      c = c.next();
    }
    if (c.valid()) {
      SExpr v;
      UNISON_TRY(v, version_list(c));
      in.version = std::string(v.text());
      UNISON_CHECK(no_more(c.next()));
    }
    return CoachCommand{std::move(in)};
  }
  if (h == "change_player_type") {
    CoachChangePlayerType t;
    SExpr c = a1;
    if (kind == CoachKind::Trainer || (c.valid() && c.is_atom() && !parse_int(c.text()))) {
      if (!c.valid() || !c.is_atom()) return expected_at(c, "a team name", end_of(cmd));
      t.team = std::string(c.text());
      c = c.next();
    }
    if (!num(c, t.unum)) return expected_at(c, "a uniform number", end_of(cmd));
    if (!num(c.next(), t.type)) return expected_at(c.next(), "a player type", end_of(cmd));
    UNISON_CHECK(no_more(c.next().next()));
    return CoachCommand{std::move(t)};
  }
  if (h == "say") {
    if (!a1.valid()) return expected_at(a1, "a message", end_of(cmd));
    UNISON_CHECK(no_more(a2));
    return CoachCommand{CoachSay{std::string(a1.source().empty() ? a1.text() : a1.source())}};
  }
  if (h == "eye") {
    if (!a1.is("on") && !a1.is("off")) return expected_at(a1, "on or off", end_of(cmd));
    UNISON_CHECK(no_more(a2));
    return CoachCommand{Eye{a1.is("on")}};
  }
  if (h == "ear") {
    Ear e;
    UNISON_TRY(e, parse_ear(cmd));
    return CoachCommand{std::move(e)};
  }
  if (h == "change_mode") {
    if (!a1.valid() || !a1.is_atom()) return expected_at(a1, "a play mode", end_of(cmd));
    UNISON_CHECK(no_more(a2));
    return CoachCommand{ChangeMode{std::string(a1.text())}};
  }
  if (h == "move") {
    TrainerMove m;
    if (a1.head() == "ball" && a1.size() == 1) {
      m.ball = true;
    } else if (a1.head() == "player" && a1.size() == 3 && a1[1].is_atom()) {
      m.ball = false;
      m.team = std::string(a1[1].text());
      if (!num(a1[2], m.unum)) return expected_at(a1[2], "a uniform number");
    } else {
      return expected_at(a1, "(ball) or (player TEAM UNUM)", end_of(cmd));
    }
    double v[5];
    int n = 0;
    SExpr c = a2;
    for (; c.valid() && n < 5; c = c.next()) {
      if (!num(c, v[n])) return expected_at(c, "a number");
      ++n;
    }
    UNISON_CHECK(no_more(c));
    if (n != 2 && n != 3 && n != 5) return expected_at(c, "X Y [Dir [VX VY]]", end_of(cmd));
    m.x = v[0];
    m.y = v[1];
    if (n >= 3) m.dir = v[2];
    if (n == 5) m.vx = v[3], m.vy = v[4];
    return CoachCommand{std::move(m)};
  }
  if (h == "compression") {
    Compression c;
    if (!num(a1, c.level)) return expected_at(a1, "a compression level", end_of(cmd));
    UNISON_CHECK(no_more(a2));
    return CoachCommand{c};
  }
  if (h == "reconnect") {
    Reconnect r;
    if (!a1.valid() || !a1.is_atom()) return expected_at(a1, "a team name", end_of(cmd));
    r.team = std::string(a1.text());
    UNISON_CHECK(no_more(a2));
    return CoachCommand{std::move(r)};
  }
  std::optional<CoachCommand> bare;
  if (h == "done")
    bare = Done{};
  else if (h == "bye")
    bare = Bye{};
  else if (h == "look")
    bare = Look{};
  else if (h == "check_ball")
    bare = CheckBall{};
  else if (h == "team_names")
    bare = TeamNames{};
  else if (h == "start")
    bare = Start{};
  else if (h == "recover")
    bare = Recover{};
  if (bare) {
    UNISON_CHECK(no_more(a1));
    return *bare;
  }
  if (h.empty()) return expected_at(cmd.first(), "a command name", cmd.offset() + 1);
  return unexpected("unknown command '" + std::string(h) + "' at offset " +
                    std::to_string(cmd.first().offset()));
}

template <typename Cmd, typename ParseOne>
Expected<std::vector<Cmd>> parse_datagram(std::string_view text, ParseOne&& one) {
  SExprTree tree;
  if (auto r = tree.parse(text); !r) return unexpected(r.error());
  if (tree.size() == 0) return unexpected("empty datagram");
  std::vector<Cmd> out;
  out.reserve(tree.size());
  for (SExpr c : tree.root()) {
    if (!c.is_list()) return expected_at(c, "'('");
    auto r = one(c);
    if (!r) return unexpected(r.error());
    out.push_back(std::move(*r));
  }
  return out;
}

}  // namespace

std::optional<BodyCommand> body_command(const PlayerCommand& c) {
  return std::visit(
      [](const auto& x) -> std::optional<BodyCommand> {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_constructible_v<BodyCommand, T>)
          return BodyCommand{x};
        else
          return std::nullopt;
      },
      c);
}

std::string_view kind_name(const PlayerCommand& c) {
  static constexpr std::string_view kNames[] = {
      "init",  "reconnect", "bye", "dash",        "turn",         "turn_neck",   "kick",        "tackle",
      "catch", "move",      "say", "change_view", "change_focus", "attentionto", "pointto",     "sense_body",
      "score", "done",      "ear", "clang",       "synch_see",    "compression", "gaussian_see"};
  return kNames[c.index()];
}

std::string_view kind_name(const CoachCommand& c) {
  static constexpr std::string_view kNames[] = {
      "init",        "done", "bye",         "change_player_type", "say",   "eye",
      "ear",         "look", "check_ball",  "team_names",         "start", "recover",
      "change_mode", "move", "compression", "reconnect"};
  return kNames[c.index()];
}

Expected<std::vector<PlayerCommand>> parse_player_commands(std::string_view text, int version) {
  return parse_datagram<PlayerCommand>(
      text, [version](const SExpr& c) { return parse_player_command(c, version); });
}

Expected<std::vector<CoachCommand>> parse_coach_commands(std::string_view text, CoachKind kind, int version) {
  return parse_datagram<CoachCommand>(
      text, [kind, version](const SExpr& c) { return parse_coach_command(c, kind, version); });
}

void append(std::string& out, const PlayerCommand& cmd) {
  std::visit(
      [&out](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, Dash>) {
          out += "(dash";
          if (c.bipedal()) {
            if (c.left) out += " (l", sp(out, c.left->power), sp(out, c.left->dir), out += ')';
            if (c.right) out += " (r", sp(out, c.right->power), sp(out, c.right->dir), out += ')';
          } else {
            sp(out, c.power);
            if (c.dir) sp(out, *c.dir);
          }
          out += ')';
        } else if constexpr (std::is_same_v<T, Turn>) {
          out += "(turn", sp(out, c.moment), out += ')';
        } else if constexpr (std::is_same_v<T, TurnNeck>) {
          out += "(turn_neck", sp(out, c.moment), out += ')';
        } else if constexpr (std::is_same_v<T, Catch>) {
          out += "(catch", sp(out, c.dir), out += ')';
        } else if constexpr (std::is_same_v<T, Kick>) {
          out += "(kick", sp(out, c.power), sp(out, c.dir), out += ')';
        } else if constexpr (std::is_same_v<T, Tackle>) {
          out += "(tackle", sp(out, c.power_or_angle);
          if (c.foul) out += *c.foul ? " true" : " false";
          out += ')';
        } else if constexpr (std::is_same_v<T, Move>) {
          out += "(move", sp(out, c.x), sp(out, c.y), out += ')';
        } else if constexpr (std::is_same_v<T, Say>) {
          out += "(say ";
          if (c.quoted)
            append_quoted(out, c.message);
          else
            append_str(out, c.message);
          out += ')';
        } else if constexpr (std::is_same_v<T, ChangeView>) {
          out += "(change_view ";
          append_str(out, view_width_name(c.width));
          if (c.quality) out += ' ', append_str(out, view_quality_name(*c.quality));
          out += ')';
        } else if constexpr (std::is_same_v<T, ChangeFocus>) {
          out += "(change_focus", sp(out, c.dist), sp(out, c.dir), out += ')';
        } else if constexpr (std::is_same_v<T, AttentionTo>) {
          out += "(attentionto ";
          if (c.team)
            append_str(out, *c.team), out += ' ', append_int(out, c.unum);
          else
            out += "off";
          out += ')';
        } else if constexpr (std::is_same_v<T, PointTo>) {
          out += "(pointto";
          if (c.dist)
            sp(out, *c.dist), sp(out, c.dir);
          else
            out += " off";
          out += ')';
        } else if constexpr (std::is_same_v<T, PlayerInit>) {
          out += "(init ";
          append_str(out, c.team);
          if (c.version) out += " (version", sp(out, *c.version), out += ')';
          if (c.goalie) out += " (goalie)";
          out += ')';
        } else if constexpr (std::is_same_v<T, Reconnect>) {
          out += "(reconnect ";
          append_str(out, c.team);
          if (c.unum) out += ' ', append_int(out, *c.unum);
          out += ')';
        } else if constexpr (std::is_same_v<T, Ear>) {
          append_ear(out, c);
        } else if constexpr (std::is_same_v<T, Clang>) {
          out += "(clang (ver ", append_int(out, c.min), out += ' ', append_int(out, c.max), out += "))";
        } else if constexpr (std::is_same_v<T, Compression>) {
          out += "(compression ", append_int(out, c.level), out += ')';
        } else if constexpr (std::is_same_v<T, Bye>) {
          out += "(bye)";
        } else if constexpr (std::is_same_v<T, Done>) {
          out += "(done)";
        } else if constexpr (std::is_same_v<T, SenseBodyRequest>) {
          out += "(sense_body)";
        } else if constexpr (std::is_same_v<T, ScoreRequest>) {
          out += "(score)";
        } else if constexpr (std::is_same_v<T, SynchSee>) {
          out += "(synch_see)";
        } else if constexpr (std::is_same_v<T, GaussianSee>) {
          out += "(gaussian_see)";
        }
      },
      cmd);
}

std::string to_string(const std::vector<PlayerCommand>& cmds) {
  std::string out;
  out.reserve(64);
  for (const auto& c : cmds) append(out, c);
  return out;
}

void append(std::string& out, const CoachCommand& cmd) {
  std::visit(
      [&out](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, CoachInit>) {
          out += "(init";
          if (c.team) out += ' ', append_str(out, *c.team);
          if (c.version) out += " (version ", append_str(out, *c.version), out += ')';
          out += ')';
        } else if constexpr (std::is_same_v<T, CoachChangePlayerType>) {
          out += "(change_player_type ";
          if (c.team) append_str(out, *c.team), out += ' ';
          append_int(out, c.unum);
          out += ' ';
          append_int(out, c.type);
          out += ')';
        } else if constexpr (std::is_same_v<T, CoachSay>) {
          out += "(say ", append_str(out, c.content), out += ')';
        } else if constexpr (std::is_same_v<T, Eye>) {
          out += c.on ? "(eye on)" : "(eye off)";
        } else if constexpr (std::is_same_v<T, Ear>) {
          append_ear(out, c);
        } else if constexpr (std::is_same_v<T, ChangeMode>) {
          out += "(change_mode ", append_str(out, c.mode), out += ')';
        } else if constexpr (std::is_same_v<T, TrainerMove>) {
          out += "(move ";
          if (c.ball) {
            out += "(ball)";
          } else {
            out += "(player ", append_str(out, c.team), out += ' ', append_int(out, c.unum), out += ')';
          }
          sp(out, c.x), sp(out, c.y);
          if (c.dir) sp(out, *c.dir);
          if (c.vx) sp(out, *c.vx), sp(out, c.vy.value_or(0.0));
          out += ')';
        } else if constexpr (std::is_same_v<T, Compression>) {
          out += "(compression ", append_int(out, c.level), out += ')';
        } else if constexpr (std::is_same_v<T, Reconnect>) {
          out += "(reconnect ", append_str(out, c.team), out += ')';
        } else if constexpr (std::is_same_v<T, Done>) {
          out += "(done)";
        } else if constexpr (std::is_same_v<T, Bye>) {
          out += "(bye)";
        } else if constexpr (std::is_same_v<T, Look>) {
          out += "(look)";
        } else if constexpr (std::is_same_v<T, CheckBall>) {
          out += "(check_ball)";
        } else if constexpr (std::is_same_v<T, TeamNames>) {
          out += "(team_names)";
        } else if constexpr (std::is_same_v<T, Start>) {
          out += "(start)";
        } else if constexpr (std::is_same_v<T, Recover>) {
          out += "(recover)";
        }
      },
      cmd);
}

std::string to_string(const std::vector<CoachCommand>& cmds) {
  std::string out;
  for (const auto& c : cmds) append(out, c);
  return out;
}

}  // namespace unison::protocol
