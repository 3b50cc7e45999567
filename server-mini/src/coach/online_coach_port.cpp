// The online coach of rcssserver 19 (Stadium::parseOnlineCoachInit, coach.cpp
// OnlineCoach::parse_command).
#include "online_coach_port.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../player_sessions.hpp"
#include "../protocol_versions.hpp"
#include "coach_commands.hpp"
#include "scan.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/coach_view.hpp"
#include "unison/server/match_control.hpp"
#include "unison/server/net/admission.hpp"

namespace unison::server {

using detail::Scan;

namespace {

/// rcssserver's default (and minimum) online coach version.
constexpr double kMinCoachVersion = 5.0;
/// [characters] %15[+-_a-zA-Z0-9]: the longest team name read.
constexpr std::size_t kTeamScanMax = 15;
/// [characters] the longest coach name read.
constexpr std::size_t kCoachNameScanMax = 127;
/// [characters] %15[^ ()]: the longest word read after a uniform number (goalie).
constexpr std::size_t kModeScanMax = 15;
/// The clang versions (ver 7 8) our coaches' messages need a player to understand.
constexpr int kClangVersionMin = 7, kClangVersionMax = 8;
/// team_graphic: the tile grid of rcssserver's 256x64 team graphic, in 8x8-pixel tiles.
constexpr long kGraphicTilesX = 32, kGraphicTilesY = 8;
constexpr int kGraphicTileSize = 8;  ///< [pixels] the only tile size rcssserver takes
/// Numbers read for a uniform number or a player type are clamped to these before the
/// substitution checks (which refuse them anyway), so that the casts cannot overflow.
constexpr long kMaxUnumRead = 99, kMaxTypeRead = 1000;

/// rcssserver's team-name scanset [+-_a-zA-Z0-9]: a range 0x2B..0x5F, letters and digits.
bool team_char(char c) {
  const auto u = static_cast<unsigned char>(c);
  return std::isalnum(u) || (u >= 0x2B && u <= 0x5F);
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
  static constexpr std::pair<std::string_view, ClangKind> kHeads[] = {
      {"freeform", ClangKind::Freeform}, {"info", ClangKind::Info}, {"advice", ClangKind::Advice},
      {"define", ClangKind::Define},     {"meta", ClangKind::Meta}, {"delete", ClangKind::Del},
      {"rule", ClangKind::Rule}};
  const auto known =
      std::find_if(std::begin(kHeads), std::end(kHeads), [&](const auto& h) { return h.first == *head; });
  if (known == std::end(kHeads)) return std::nullopt;
  const ClangKind kind = known->second;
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

std::string clang_announcement(const PlayerSession& c) {
  return fmt::format("(clang (ver (p \"{}\" {}{}) {} {}))", c.team, c.id.unum, c.goalie ? " goalie" : "",
                     c.clang->min, c.clang->max);
}

OnlineCoachPort::OnlineCoachPort(const Options& options, Match& match, const std::vector<PlayerType>& types,
                                 PlayerSessions& sessions, std::array<TypeBook, 2>& books,
                                 MatchControl& control, const SocketFactory& new_socket, ServerStats& stats)
    : options_(options),
      match_(match),
      types_(types),
      sessions_(sessions),
      books_(books),
      control_(control),
      new_socket_(new_socket),
      stats_(stats) {}

void OnlineCoachPort::send(OnlineCoach& co, std::string_view text) {
  if (co.connected && co.socket) send_message(*co.socket, co.peer, text);
}

void OnlineCoachPort::illegal(OnlineCoach& co) {
  ++stats_.bad_commands;
  send(co, "(error illegal_command_form)");
}

void OnlineCoachPort::hear(std::string_view message) {
  for (auto& co : coaches_)
    if (co->connected) send(*co, message);
}

void OnlineCoachPort::announce_clang(const PlayerSession& c) {
  for (auto& co : coaches_)
    if (co->connected) send(*co, clang_announcement(c));
}

void OnlineCoachPort::announce_substitution(PlayerId id, int type) {
  for (auto& co : coaches_) {
    if (!co->connected || co->version < kVersionChangePlayerType) continue;
    send(*co, change_player_type_message(id, type, co->side));
  }
}

bool OnlineCoachPort::all_done() const {
  return std::all_of(coaches_.begin(), coaches_.end(),
                     [](const auto& co) { return !co->connected || !co->eye || co->wait.done; });
}

int OnlineCoachPort::end_synch_cycle(int max_misses) {
  int gone = 0;
  for (auto& co : coaches_)
    if (co->connected && co->wait.end_cycle(co->eye, max_misses)) {
      co->eye = false;
      ++gone;
    }
  return gone;
}

void OnlineCoachPort::handle_port(const net::Datagram& d) {
  const auto admitted = admit_datagram(d, static_cast<std::size_t>(options_.mini.max_datagram), stats_);
  if (!admitted) return;
  std::string_view text = admitted->text;
  auto reply = [&](std::string_view msg) { send_message(*port_, d.from, msg); };
  for (auto& co : coaches_)
    if (co->connected && co->peer == d.from) {
      send(*co, "(error only_init_allowed_on_init_port)");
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
  auto team = s.set(team_char, kTeamScanMax);
  if (!team) {
    reply("(error illegal_command_form)");
    return;
  }
  s.ws();
  double version = kMinCoachVersion;
  std::string_view rest = s.rest();
  if (!rest.empty() && rest.front() != '(') {
    Scan c(rest);
    auto coach_name = c.set(team_char, kCoachNameScanMax);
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
    if (*num < kMinCoachVersion) {
      reply("(error illegal_client_version)");
      return;
    }
    version = *num;
  }
  const auto side = sessions_.registry().side_of(*team);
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
  auto nc = std::make_unique<OnlineCoach>();
  nc->side = *side;
  nc->version = version;
  nc->peer = d.from;
  nc->socket = std::move(*sock);
  if (options_.server.say_coach_cnt_max >= 0) nc->freeform_limit = options_.server.say_coach_cnt_max;
  OnlineCoach& co = *nc;
  coaches_.push_back(std::move(nc));
  send_init(co);
}

void OnlineCoachPort::send_init(OnlineCoach& co) {
  // InitSenderOnlineCoach: (init l ok), the parameters, the substitutions so far, then the clang
  // versions of every player that announced them.
  send(co, fmt::format("(init {} ok)", side_char(co.side)));
  if (co.version >= kVersionChangePlayerType) {
    send_parameters(options_, types_, params_version(co.version), [&](std::string_view m) { send(co, m); });
    for (const PlayerState& q : match_.players()) {
      if (!books_[q.id.side == Side::Left ? 0 : 1].substituted(q.id.unum)) continue;
      send(co, change_player_type_message(q.id, q.type_id, co.side));
    }
  }
  if (co.version >= kVersionNulWarning) {
    for (const auto& c : sessions_.all())
      if (c->connected && c->clang && c->clang->max > 0) send(co, clang_announcement(*c));
  }
}

void OnlineCoachPort::handle(OnlineCoach& co, const net::Datagram& d) {
  if (!co.connected) return;  // said bye
  const auto admitted = admit_datagram(d, static_cast<std::size_t>(options_.mini.max_datagram), stats_);
  if (!admitted) return;
  if (!admitted->nul_terminated && co.version >= kVersionNulWarning)
    send(co, "(warning message_not_null_terminated)");
  command(co, admitted->text);
}

void OnlineCoachPort::command(OnlineCoach& co, std::string_view text) {
  Match& m = match_;
  const auto name = detail::command_name(text);
  if (!name) {
    illegal(co);
    return;
  }
  const std::string& com = *name;
  if (com == "check_ball") {
    send(co, check_ball_reply(options_.server, m));
  } else if (com == "look") {
    send(co, serialize_global_view(m, true, static_cast<int>(co.version),
                                   [this](PlayerId id) { return sessions_.pointing_dir(id); }));
  } else if (com == "team_names") {
    send(co, team_names_reply(m));
  } else if (com == "say") {
    say(co, text);
  } else if (com == "bye") {
    co.connected = false;
  } else if (com == "eye") {
    const auto on = read_on_off(text, "eye");
    if (!on) {
      illegal(co);
      return;
    }
    co.eye = *on;
    send(co, co.eye ? "(ok eye on)" : "(ok eye off)");
  } else if (com == "change_player_type") {
    change_player_type(co, text);
  } else if (com == "done") {
    co.wait.done = true;
  } else if (com == "compression") {
    const auto level = read_compression(text);
    if (!level) {
      illegal(co);
      return;
    }
    send(co, compression_reply(*level));
  } else if (com == "team_graphic") {
    team_graphic(co, text);
  } else {
    ++stats_.bad_commands;
    send(co, "(error unknown_command)");
  }
}

void OnlineCoachPort::team_graphic(OnlineCoach& co, std::string_view text) {
  if (match_.mode() != PlayMode::BeforeKickOff) {
    send(co, "(warning only_before_kick_off)");
    return;
  }
  Scan s(text);
  std::optional<long> x, y;
  if (s.lit('(') && s.word("team_graphic") && s.lit('(')) {
    x = s.integer();
    if (x) y = s.integer();
  }
  if (!x || !y || *x < 0 || *y < 0) {
    illegal(co);
    return;
  }
  if (*x >= kGraphicTilesX || *y >= kGraphicTilesY) send(co, "(warning invalid_tile_location)");
  // XPM tile: quoted rows, the first "W H NCOLORS CPP".
  std::vector<std::string_view> rows;
  std::string_view rest = s.rest();
  for (std::size_t q = rest.find('"'); q != std::string_view::npos; q = rest.find('"')) {
    const auto e = rest.find('"', q + 1);
    if (e == std::string_view::npos) break;
    rows.push_back(rest.substr(q + 1, e - q - 1));
    rest = rest.substr(e + 1);
  }
  int w = 0, h = 0, ncolors = 0, cpp = 0;
  if (rows.empty() || std::sscanf(std::string(rows[0]).c_str(), "%d %d %d %d", &w, &h, &ncolors, &cpp) != 4 ||
      static_cast<int>(rows.size()) != 1 + ncolors + h) {
    send(co, "(error invalid_xpm_data)");
    return;
  }
  if (w != kGraphicTileSize || h != kGraphicTileSize) {
    send(co, "(warning invalid_tile_size)");
    return;
  }
  send(co, fmt::format("(ok team_graphic {} {})", *x, *y));
}

void OnlineCoachPort::change_player_type(OnlineCoach& co, std::string_view text) {
  Match& m = match_;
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
        auto word = after.set([](char c) { return c != ' ' && c != '(' && c != ')'; }, kModeScanMax);
        goalie = word && word->starts_with("goalie") && after.lit(')');
      } else if (!s.lit(')')) {
        type.reset();
      }
    }
  }
  if (!unum || (!type && !goalie)) {
    illegal(co);
    return;
  }
  TypeBook& book = books_[co.side == Side::Left ? 0 : 1];
  if (goalie) {
    // OnlineCoach::change_player_type_goalie: not in play_on / a penalty kick; only when the
    // team has no goalie; the player becomes the goalie.
    if (m.mode() == PlayMode::PlayOn) {
      send(co, "(warning cannot_change_goalie_while_playon)");
      return;
    }
    if (m.mode() == PlayMode::PenaltyReadyLeft || m.mode() == PlayMode::PenaltyReadyRight ||
        m.mode() == PlayMode::PenaltyTakenLeft || m.mode() == PlayMode::PenaltyTakenRight) {
      send(co, "(warning cannot_change_goalie_while_penalty_taken)");
      return;
    }
    PlayerState* target = nullptr;
    for (PlayerState& p : m.players()) {
      if (p.id.side != co.side || !p.enabled) continue;
      if (p.goalie) {
        send(co, "(error goalie_already_exists)");
        return;
      }
      if (p.id.unum == *unum) target = &p;
    }
    if (!target) {
      send(co, "(warning no_such_player)");
      return;
    }
    target->goalie = true;
    for (const auto& c : sessions_.all())
      if (c->id == target->id) c->goalie = true;
    send(co, fmt::format("(ok change_player_type {} goalie)", *unum));
    return;
  }
  if (auto refusal =
          online_substitution_refusal(book, options_.player, options_.server, m.mode(), m.time(),
                                      static_cast<Unum>(std::clamp<long>(*unum, -1, kMaxUnumRead)),
                                      static_cast<int>(std::clamp<long>(*type, -1, kMaxTypeRead)))) {
    send(co, *refusal);
    return;
  }
  control_.substitute(PlayerId{co.side, static_cast<Unum>(*unum)}, static_cast<int>(*type));
  send(co, fmt::format("(ok change_player_type {} {})", *unum, *type));
}

void OnlineCoachPort::say(OnlineCoach& co, std::string_view text) {
  Match& m = match_;
  const ServerParams& sp = options_.server;
  if (co.version < kVersionChangePlayerType) {
    // Protocol < 7: an unquoted freeform message, only outside play_on.
    if (m.mode() == PlayMode::PlayOn) {
      send(co, "(warning cannot_say_while_playon)");
      return;
    }
    if (co.freeform_limit && co.freeform_said >= *co.freeform_limit) {
      send(co, "(error said_too_many_messages)");
      return;
    }
    const auto msg = read_unquoted_say(text);
    if (!msg) {
      send(co, "(error illegal_command_form)");
      return;
    }
    ++co.freeform_said;
    co.queue.push_back(CoachMessage{m.time(), fit_coach_say(*msg, sp.say_coach_msg_size)});
    send(co, "(ok say)");
    return;
  }
  auto parsed = read_clang_say(text);
  if (!parsed) {
    send(co, "(error could_not_parse_say)");
    return;
  }
  const bool play_on = m.mode() == PlayMode::PlayOn;
  // OnlineCoach::update_messages_left: the clang windows refill every clang_win_size cycles.
  if (!co.window_start || m.time() - *co.window_start >= sp.clang_win_size) {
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
    send(co, error);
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
        send(co, "(error cannot_say_freeform_while_playon)");
      } else if (!co.freeform_limit || co.freeform_said < *co.freeform_limit) {
        ++co.freeform_said;
        queue = true;
      } else {
        send(co, "(error said_too_many_freeform_messages)");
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
    send(co, "(ok say)");
  }
}

void OnlineCoachPort::deliver_messages(std::string& buf) {
  const Match& m = match_;
  for (auto& co : coaches_) {
    // OnlineCoach::check_message_queue: in order, each one once play is stopped or
    // clang_mess_delay cycles after it was said (rcssserver's loop does not stop at
    // clang_mess_per_cycle, so every due message goes out).
    while (!co->queue.empty()) {
      const CoachMessage& msg = co->queue.front();
      if (m.mode() == PlayMode::PlayOn && m.time() - msg.received < options_.server.clang_mess_delay) break;
      const std::string sender = co->side == Side::Left ? "online_coach_left" : "online_coach_right";
      for (const auto& c : sessions_.all()) {
        if (!c->connected || c->id.side != co->side) continue;
        // A player that never announced a clang version range including 7 gets
        // (unsupported_clang) instead of the message (E1.128).
        const bool supported =
            co->version < kVersionChangePlayerType ||
            (c->clang && c->clang->min <= kClangVersionMax && c->clang->max >= kClangVersionMin);
        buf = fmt::format("(hear {} {} {})", m.time(), sender, supported ? msg.text : "(unsupported_clang)");
        c->send(buf);
      }
      co->queue.pop_front();
    }
  }
}

void OnlineCoachPort::send_global_views(bool think) {
  const Match& m = match_;
  for (auto& co : coaches_) {
    if (!co->connected || !co->eye) continue;
    send(*co, serialize_global_view(m, false, static_cast<int>(co->version),
                                    [this](PlayerId id) { return sessions_.pointing_dir(id); }));
    if (think) send(*co, "(think)");
  }
}

}  // namespace unison::server
