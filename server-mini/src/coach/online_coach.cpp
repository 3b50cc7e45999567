// The online coach of rcssserver 19 (Stadium::parseOnlineCoachInit, coach.cpp
// OnlineCoach::parse_command): init on port 6002 with a port of its own afterwards,
// change_player_type under the substitution rules, say (clang / freeform) within the coach
// message rules, eye (see_global every cycle), look, team_names, check_ball, team_graphic, done.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "../server_internal.hpp"
#include "scan.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/coach_view.hpp"

namespace unison::server {

using detail::Scan;

namespace {

/// rcssserver's team-name scanset [+-_a-zA-Z0-9]: a range 0x2B..0x5F, letters and digits.
bool team_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalnum(u) || (u >= 0x2B && u <= 0x5F);
}

bool mode_char(char c) {
  return c != ' ' && c != '(' && c != ')' && !std::isspace(static_cast<unsigned char>(c));
}

/// The clang message types rcssserver's coach language parser knows.
enum class ClangKind { Freeform, Info, Advice, Define, Meta, Del, Rule };

/// A minimal reading of `(say MSG)`: MSG is one parenthesized clang message whose head names its
/// type; a freeform message must be `(freeform "text")`. The full clang grammar (conditions,
/// directives, regions) is not checked. nullopt = (error could_not_parse_say).
std::optional<std::pair<ClangKind, std::string>> read_clang_say(std::string_view text) {
  Scan s(text);
  if (!s.lit('(') || !s.word("say")) return std::nullopt;
  s.ws();
  const std::size_t start = s.pos();
  if (!s.lit('(', false)) return std::nullopt;
  s.ws();
  auto head = s.set(detail::command_char);
  if (!head) return std::nullopt;
  ClangKind kind{};
  if (*head == "freeform")
    kind = ClangKind::Freeform;
  else if (*head == "info")
    kind = ClangKind::Info;
  else if (*head == "advice")
    kind = ClangKind::Advice;
  else if (*head == "define")
    kind = ClangKind::Define;
  else if (*head == "meta")
    kind = ClangKind::Meta;
  else if (*head == "delete")
    kind = ClangKind::Del;
  else if (*head == "rule")
    kind = ClangKind::Rule;
  else
    return std::nullopt;
  // Balanced to the closing parenthesis of the message (quotes hide parentheses).
  std::string_view rest = text.substr(s.pos());
  int depth = 1;
  bool quote = false;
  std::size_t i = 0;
  for (; i < rest.size() && depth > 0; ++i) {
    const char c = rest[i];
    if (c == '"') quote = !quote;
    if (quote) continue;
    if (c == '(') ++depth;
    if (c == ')') --depth;
  }
  if (depth != 0) return std::nullopt;
  const std::string_view msg = text.substr(start, s.pos() - start + i);
  Scan tail(text.substr(s.pos() + i));
  if (!tail.lit(')')) return std::nullopt;
  tail.ws();
  if (!tail.at_end()) return std::nullopt;
  if (kind == ClangKind::Freeform) {
    Scan f(msg);
    f.lit('(');
    f.word("freeform");
    f.ws();
    if (!f.lit('"', false)) return std::nullopt;
    const std::string_view after = f.rest();
    const auto q = after.find('"');
    if (q == std::string_view::npos) return std::nullopt;
    Scan end(after.substr(q + 1));
    if (!end.lit(')')) return std::nullopt;
    end.ws();
    if (!end.at_end()) return std::nullopt;
  }
  return std::make_pair(kind, std::string(msg));
}

}  // namespace

void Server::send_coach(Coach& co, std::string_view text) {
  if (co.connected && co.socket) send(*co.socket, co.peer, text);
}

void Server::handle_coach_port(const net::Datagram& d) {
  ++stats_.datagrams;
  if (d.data.size() > static_cast<std::size_t>(options_.mini.max_datagram)) {
    ++stats_.dropped_oversized;
    return;
  }
  std::string_view text = protocol::truncate_at_nul(d.data);
  if (detail::is_binary(text)) {
    ++stats_.dropped_binary;
    return;
  }
  auto reply = [&](std::string_view msg) { send(*coach_port_, d.from, msg); };
  for (auto& co : coaches_)
    if (co->connected && co->peer == d.from) {
      send_coach(*co, "(error only_init_allowed_on_init_port)");
      return;
    }
  if (!text.empty() && text.back() == '\n') text.remove_suffix(1);
  if (!text.starts_with("(init")) {
    reply("(error illegal_command_form)");
    return;
  }
  // " ( init %15[+-_a-zA-Z0-9] %n ", an optional coach name, then an optional (version V).
  Scan s(text);
  s.lit('(');
  s.word("init");
  s.ws();
  auto team = s.set(team_char, 15);
  if (!team) {
    reply("(error illegal_command_form)");
    return;
  }
  s.ws();
  double version = 5.0;  // rcssserver's default (and minimum) online coach version
  std::string_view rest = s.rest();
  if (!rest.empty() && rest.front() != '(') {
    Scan c(rest);
    auto coach_name = c.set(team_char, 127);
    if (!coach_name) {
      reply("(error illegal_command_form)");
      return;
    }
    c.ws();
    const std::string_view after = c.rest();
    // The scan stops at the first character outside the set; a name followed by anything but
    // '(' ')' or a space is too long or illegal. (A space before it was skipped already.)
    if (!after.empty() && after.front() != '(' && after.front() != ')' && c.pos() == coach_name->size()) {
      reply("(error illegal_coachname_or_too_long_coachname)");
      return;
    }
    rest = after;
  }
  const auto open = rest.find('(');
  rest = open == std::string_view::npos ? std::string_view{} : rest.substr(open);
  if (rest.starts_with("(version")) {
    Scan v(rest);
    v.lit('(');
    v.word("version");
    auto num = v.number();
    if (!num || !v.lit(')')) {
      reply("(error illegal_command_form)");
      return;
    }
    v.ws();
    const std::string_view after = v.rest();
    if (!after.empty() && after.front() != '(' && after.front() != ')') {
      reply("(error illegal_client_version)");
      return;
    }
    if (*num < 5.0) {
      reply("(error illegal_client_version)");
      return;
    }
    version = *num;
  }
  const auto side = registry_.side_of(*team);
  if (!side) {
    reply("(error no_such_team)");
    return;
  }
  for (const auto& c : coaches_)
    if (c->connected && c->side == *side) {
      reply("(error already_have_coach)");
      return;
    }
  auto sock = new_socket_();
  if (!sock) {
    reply("(error connection_failed)");
    return;
  }
  auto nc = std::make_unique<Coach>();
  nc->side = *side;
  nc->version = version;
  nc->peer = d.from;
  nc->socket = std::move(*sock);
  nc->freeform_allowed = options_.server.say_coach_cnt_max;
  Coach& co = *nc;
  coaches_.push_back(std::move(nc));
  send_coach_init(co);
}

void Server::send_coach_init(Coach& co) {
  // InitSenderOnlineCoach: (init l ok), the parameters, the substitutions so far, then the clang
  // versions of every player that announced them.
  send_coach(co, fmt::format("(init {} ok)", side_char(co.side)));
  if (co.version >= 7.0) {
    const int pversion = co.version >= 19.0 ? 19 : 18;
    send_coach(co, protocol::serialize(options_.server, pversion));
    send_coach(co, protocol::serialize(options_.player));
    for (const PlayerType& t : types_) send_coach(co, protocol::serialize(t, pversion));
    for (const PlayerState& q : match_->players()) {
      if (!type_book(q.id.side).substituted(q.id.unum)) continue;
      if (q.id.side == co.side)
        send_coach(co, fmt::format("(change_player_type {} {})", q.id.unum, q.type_id));
      else
        send_coach(co, fmt::format("(change_player_type {})", q.id.unum));
    }
  }
  if (co.version >= 8.0) {
    for (const auto& c : clients_)
      if (c->connected && c->clang_max > 0)
        send_coach(co, fmt::format("(clang (ver (p \"{}\" {}{}) {} {}))", c->team, c->id.unum,
                                   c->goalie ? " goalie" : "", c->clang_min, c->clang_max));
  }
}

void Server::handle_coach(Coach& co, const net::Datagram& d) {
  ++stats_.datagrams;
  if (!co.connected) return;  // said bye
  if (d.data.size() > static_cast<std::size_t>(options_.mini.max_datagram)) {
    ++stats_.dropped_oversized;
    return;
  }
  const bool nul_terminated = d.data.find('\0') != std::string::npos;
  const std::string_view text = protocol::truncate_at_nul(d.data);
  if (detail::is_binary(text)) {
    ++stats_.dropped_binary;
    return;
  }
  if (!nul_terminated && co.version >= 8.0) send_coach(co, "(warning message_not_null_terminated)");
  coach_command(co, text);
}

void Server::coach_command(Coach& co, std::string_view text) {
  Match& m = *match_;
  const auto name = detail::command_name(text);
  if (!name) {
    ++stats_.bad_commands;
    send_coach(co, "(error illegal_command_form)");
    return;
  }
  const std::string& com = *name;
  if (com == "check_ball") {
    send_coach(co, fmt::format("(ok check_ball {} {})", m.time(),
                               to_string(ball_position(options_.server, m.ball().pos))));
  } else if (com == "look") {
    send_coach(co, serialize_global_view(m, true, static_cast<int>(co.version),
                                         [this](PlayerId id) { return pointing_dir(id); }));
  } else if (com == "team_names") {
    std::string out = "(ok team_names";
    if (!m.team(Side::Left).name.empty()) out += fmt::format(" (team l {})", m.team(Side::Left).name);
    if (!m.team(Side::Right).name.empty()) out += fmt::format(" (team r {})", m.team(Side::Right).name);
    out += ")\n";
    send_coach(co, out);
  } else if (com == "say") {
    coach_say(co, text);
  } else if (com == "bye") {
    co.connected = false;
  } else if (com == "eye") {
    Scan s(text);
    std::optional<std::string_view> mode;
    if (s.lit('(') && s.word("eye")) {
      s.ws();
      mode = s.set(mode_char, 15);
    }
    if (!mode || (*mode != "on" && *mode != "off")) {
      ++stats_.bad_commands;
      send_coach(co, "(error illegal_command_form)");
      return;
    }
    co.eye = *mode == "on";
    send_coach(co, co.eye ? "(ok eye on)" : "(ok eye off)");
  } else if (com == "change_player_type") {
    coach_change_player_type(co, text);
  } else if (com == "done") {
    co.done = true;
  } else if (com == "compression") {
    Scan s(text);
    std::optional<long> level;
    if (s.lit('(') && s.word("compression")) level = s.integer();
    if (!level || *level > 9) {
      ++stats_.bad_commands;
      send_coach(co, "(error illegal_command_form)");
      return;
    }
    if (*level <= 0)
      send_coach(co, fmt::format("(ok compression {})", *level));
    else
      send_coach(co, "(warning compression_unsupported)");
  } else if (com == "team_graphic") {
    if (m.mode() != PlayMode::BeforeKickOff) {
      send_coach(co, "(warning only_before_kick_off)");
      return;
    }
    Scan s(text);
    std::optional<long> x, y;
    if (s.lit('(') && s.word("team_graphic") && s.lit('(')) {
      x = s.integer();
      if (x) y = s.integer();
    }
    if (!x || !y || *x < 0 || *y < 0) {
      ++stats_.bad_commands;
      send_coach(co, "(error illegal_command_form)");
      return;
    }
    if (*x >= 32 || *y >= 8) send_coach(co, "(warning invalid_tile_location)");
    // XPM tile: quoted rows, the first "W H NCOLORS CPP"; rcssserver wants 8x8 tiles.
    std::vector<std::string_view> rows;
    std::string_view rest = s.rest();
    for (std::size_t q = rest.find('"'); q != std::string_view::npos; q = rest.find('"')) {
      const auto e = rest.find('"', q + 1);
      if (e == std::string_view::npos) break;
      rows.push_back(rest.substr(q + 1, e - q - 1));
      rest = rest.substr(e + 1);
    }
    int w = 0, h = 0, ncolors = 0, cpp = 0;
    if (rows.empty() ||
        std::sscanf(std::string(rows[0]).c_str(), "%d %d %d %d", &w, &h, &ncolors, &cpp) != 4 ||
        static_cast<int>(rows.size()) != 1 + ncolors + h) {
      send_coach(co, "(error invalid_xpm_data)");
      return;
    }
    if (w != 8 || h != 8) {
      send_coach(co, "(warning invalid_tile_size)");
      return;
    }
    send_coach(co, fmt::format("(ok team_graphic {} {})", *x, *y));
  } else {
    ++stats_.bad_commands;
    send_coach(co, "(error unknown_command)");
  }
}

void Server::coach_change_player_type(Coach& co, std::string_view text) {
  Match& m = *match_;
  Scan s(text);
  std::optional<long> unum, type;
  bool goalie = false;
  if (s.lit('(') && s.word("change_player_type")) {
    unum = s.integer();
    if (unum) {
      Scan after = s;
      type = s.integer();
      if (!type) {
        after.ws();
        auto word = after.set([](char c) { return c != ' ' && c != '(' && c != ')'; }, 15);
        goalie = word && word->starts_with("goalie") && after.lit(')');
      } else if (!s.lit(')')) {
        type.reset();
      }
    }
  }
  if (!unum || (!type && !goalie)) {
    ++stats_.bad_commands;
    send_coach(co, "(error illegal_command_form)");
    return;
  }
  TypeBook& book = books_[co.side == Side::Left ? 0 : 1];
  if (goalie) {
    // OnlineCoach::change_player_type_goalie: not in play_on / a penalty kick; only when the
    // team has no goalie; the player becomes the goalie.
    if (m.mode() == PlayMode::PlayOn) {
      send_coach(co, "(warning cannot_change_goalie_while_playon)");
      return;
    }
    if (m.mode() == PlayMode::PenaltyReadyLeft || m.mode() == PlayMode::PenaltyReadyRight ||
        m.mode() == PlayMode::PenaltyTakenLeft || m.mode() == PlayMode::PenaltyTakenRight) {
      send_coach(co, "(warning cannot_change_goalie_while_penalty_taken)");
      return;
    }
    PlayerState* target = nullptr;
    for (PlayerState& p : m.players()) {
      if (p.id.side != co.side || !p.enabled) continue;
      if (p.goalie) {
        send_coach(co, "(error goalie_already_exists)");
        return;
      }
      if (p.id.unum == *unum) target = &p;
    }
    if (!target) {
      send_coach(co, "(warning no_such_player)");
      return;
    }
    target->goalie = true;
    for (auto& c : clients_)
      if (c->id == target->id) c->goalie = true;
    send_coach(co, fmt::format("(ok change_player_type {} goalie)", *unum));
    return;
  }
  if (auto refusal = online_substitution_refusal(book, options_.player, options_.server, m.mode(), m.time(),
                                                 static_cast<Unum>(std::clamp<long>(*unum, -1, 99)),
                                                 static_cast<int>(std::clamp<long>(*type, -1, 1000)))) {
    send_coach(co, *refusal);
    return;
  }
  substitute(PlayerId{co.side, static_cast<Unum>(*unum)}, static_cast<int>(*type));
  send_coach(co, fmt::format("(ok change_player_type {} {})", *unum, *type));
}

void Server::coach_say(Coach& co, std::string_view text) {
  Match& m = *match_;
  const ServerParams& sp = options_.server;
  if (co.version < 7.0) {
    // Protocol < 7: an unquoted freeform message, only outside play_on.
    if (m.mode() == PlayMode::PlayOn) {
      send_coach(co, "(warning cannot_say_while_playon)");
      return;
    }
    if (co.freeform_allowed >= 0 && co.freeform_said >= co.freeform_allowed) {
      send_coach(co, "(error said_too_many_messages)");
      return;
    }
    Scan s(text);
    std::optional<std::string_view> msg;
    if (s.lit('(') && s.nonspace()) {
      s.ws();
      msg = s.set([](char c) { return c == ' ' || c == '(' || c == ')' || detail::command_char(c); }, 8192);
    }
    if (!msg) {
      send_coach(co, "(error illegal_command_form)");
      return;
    }
    std::string said(*msg);
    if (said.size() > static_cast<std::size_t>(sp.say_coach_msg_size))
      said.resize(static_cast<std::size_t>(sp.say_coach_msg_size));
    else if (!said.empty() && said.back() == ')')
      said.pop_back();
    ++co.freeform_said;
    co.queue.push_back(CoachMessage{m.time(), said});
    send_coach(co, "(ok say)");
    return;
  }
  auto parsed = read_clang_say(text);
  if (!parsed) {
    send_coach(co, "(error could_not_parse_say)");
    return;
  }
  const bool play_on = m.mode() == PlayMode::PlayOn;
  // OnlineCoach::update_messages_left: the clang windows refill every clang_win_size cycles.
  if (co.window_start < 0 || m.time() - co.window_start >= sp.clang_win_size) {
    co.define_left = sp.clang_define_win;
    co.meta_left = sp.clang_meta_win;
    co.advice_left = sp.clang_advice_win;
    co.info_left = sp.clang_info_win;
    co.del_left = sp.clang_del_win;
    co.rule_left = sp.clang_rule_win;
    co.window_start = m.time();
  }
  auto windowed = [&](int& left, std::string_view error) {
    if (!play_on) return true;
    if (left > 0) {
      --left;
      return true;
    }
    send_coach(co, error);
    return false;
  };
  bool queue = false;
  switch (parsed->first) {
    case ClangKind::Freeform: {
      // canSendFreeform: always outside play_on; in play_on only in the first
      // freeform_send_period cycles of every freeform_wait_period cycles of play.
      bool can = !play_on;
      if (play_on) {
        int period = m.time() - last_playon_start_;
        if (period > sp.freeform_wait_period) {
          period %= std::max(1, sp.freeform_wait_period);
          can = period < sp.freeform_send_period;
        }
      }
      if (!can) {
        send_coach(co, "(error cannot_say_freeform_while_playon)");
      } else if (co.freeform_said < co.freeform_allowed || co.freeform_allowed < 0) {
        ++co.freeform_said;
        queue = true;
      } else {
        send_coach(co, "(error said_too_many_freeform_messages)");
      }
      break;
    }
    case ClangKind::Meta: queue = windowed(co.meta_left, "(error said_too_many_meta_messages)"); break;
    case ClangKind::Info: queue = windowed(co.info_left, "(error said_too_many_info_messages)"); break;
    case ClangKind::Advice: queue = windowed(co.advice_left, "(error said_too_many_advice_messages)"); break;
    case ClangKind::Define: queue = windowed(co.define_left, "(error said_too_many_define_messages)"); break;
    case ClangKind::Del: queue = windowed(co.del_left, "(error said_too_many_del_messages)"); break;
    case ClangKind::Rule: queue = windowed(co.rule_left, "(error said_too_many_rule_messages)"); break;
  }
  if (queue) {
    co.queue.push_back(CoachMessage{m.time(), parsed->second});
    send_coach(co, "(ok say)");
  }
}

void Server::deliver_coach_messages(std::string& buf) {
  const Match& m = *match_;
  for (auto& co : coaches_) {
    // OnlineCoach::check_message_queue: in order, each one once play is stopped or
    // clang_mess_delay cycles after it was said (rcssserver's loop does not stop at
    // clang_mess_per_cycle, so every due message goes out).
    while (!co->queue.empty()) {
      const CoachMessage& msg = co->queue.front();
      if (m.mode() == PlayMode::PlayOn && m.time() - msg.received < options_.server.clang_mess_delay) break;
      const std::string sender = co->side == Side::Left ? "online_coach_left" : "online_coach_right";
      for (auto& c : clients_) {
        if (!c->connected || c->id.side != co->side) continue;
        // A player that never announced a clang version range including 7 gets
        // (unsupported_clang) instead of the message (E1.128).
        const bool supported = co->version < 7.0 || (c->clang_min <= 8 && c->clang_max >= 7);
        buf = fmt::format("(hear {} {} {})", m.time(), sender, supported ? msg.text : "(unsupported_clang)");
        send(*c, buf);
      }
      co->queue.pop_front();
    }
  }
}

void Server::send_global_views(bool think) {
  const Match& m = *match_;
  auto pointing = [this](PlayerId id) { return pointing_dir(id); };
  if (trainer_ && trainer_->eye && trainer_->peer.port != 0) {
    send_trainer(serialize_global_view(m, false, static_cast<int>(trainer_->version), pointing));
    if (think) send_trainer("(think)");
  }
  for (auto& co : coaches_) {
    if (!co->connected || !co->eye) continue;
    send_coach(*co, serialize_global_view(m, false, static_cast<int>(co->version), pointing));
    if (think) send_coach(*co, "(think)");
  }
}

void Server::observers_hear_say(const Client& c, const std::string& message) {
  const Cycle t = match_->time();
  const std::string h = fmt::format("(hear {} (p \"{}\" {}{}) \"{}\")", t, c.team, c.id.unum,
                                    c.goalie ? " goalie" : "", message);
  if (trainer_ && trainer_->ear) send_trainer(h);
  for (auto& co : coaches_)
    if (co->connected) send_coach(*co, h);
}

}  // namespace unison::server
