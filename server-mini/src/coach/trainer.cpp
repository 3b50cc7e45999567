// The trainer (offline coach) of rcssserver 19 (coach.cpp Coach::parse_command and
// Stadium::parseCoachInit): one command per datagram, read with rcssserver's sscanf formats so
// that every reply is the real server's (fixtures golden/errors/errors.txt E2a/E2b, the physics
// and referee recordings). Coordinates are global (left-team) ones.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "../server_internal.hpp"
#include "scan.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/coach_view.hpp"

namespace unison::server {

using detail::Scan;

void Server::send_trainer(std::string_view text) {
  if (trainer_ && trainer_->socket && trainer_->peer.port != 0) send(*trainer_->socket, trainer_->peer, text);
}

void Server::handle_trainer_port(const net::Datagram& d) {
  ++stats_.datagrams;
  auto reply = [&](std::string_view msg) { send(*trainer_port_, d.from, msg); };
  if (!options_.server.coach && !options_.server.coach_w_referee) {
    reply("(error connected_offline_coach_without_coach_mode)");
    return;
  }
  if (d.data.size() > static_cast<std::size_t>(options_.mini.max_datagram)) {
    ++stats_.dropped_oversized;
    return;
  }
  const std::string_view text = protocol::truncate_at_nul(d.data);
  if (detail::is_binary(text)) {
    ++stats_.dropped_binary;
    return;
  }
  if (trainer_) {
    // The registered trainer writing to 6001 is answered from its own port (E2b.051); anyone
    // else finds the place taken (E2a.008).
    if (trainer_->peer == d.from)
      send_trainer("(error only_init_allowed_on_init_port)");
    else
      reply("(error already_have_offline_coach)");
    return;
  }
  const auto name = detail::command_name(text);
  if (!name) {
    reply("(error illegal_command_form)");
    return;
  }
  if (*name != "init") {
    // Stadium::parseCoachInit: a first datagram that is not an init kicks the game off and is
    // executed by a trainer that has no address yet, so nothing is answered (E2a.002).
    trainer_command("(start)");
    trainer_command(text);
    return;
  }
  // " ( init ( version %lf ) ) ": a missing or unreadable version is protocol 3 (E2a.004).
  double version = 3.0;
  Scan s(text);
  if (s.lit('(') && s.word("init") && s.lit('(') && s.word("version")) {
    if (auto v = s.number()) version = *v;
  }
  if (version < 1.0 || std::isnan(version)) {
    reply("(error illegal_command_form)");
    return;
  }
  auto sock = new_socket_();
  if (!sock) {
    reply("(error connection_failed)");
    return;
  }
  trainer_ = std::make_unique<Trainer>();
  trainer_->version = version;
  trainer_->socket = std::move(*sock);
  trainer_->peer = d.from;
  send_trainer("(init ok)");
  if (version >= 7.0) {
    const int pversion = version >= 19.0 ? 19 : 18;
    send_trainer(protocol::serialize(options_.server, pversion));
    send_trainer(protocol::serialize(options_.player));
    for (const PlayerType& t : types_) send_trainer(protocol::serialize(t, pversion));
  }
}

void Server::handle_trainer(const net::Datagram& d) {
  ++stats_.datagrams;
  if (d.data.size() > static_cast<std::size_t>(options_.mini.max_datagram)) {
    // rcssserver 19 crashes here (E3h: 9000 bytes without NUL); we drop and count.
    ++stats_.dropped_oversized;
    return;
  }
  const bool nul_terminated = d.data.find('\0') != std::string::npos;
  const std::string_view text = protocol::truncate_at_nul(d.data);
  if (detail::is_binary(text)) {
    ++stats_.dropped_binary;
    return;
  }
  if (!nul_terminated && trainer_->version >= 8.0) send_trainer("(warning message_not_null_terminated)");
  trainer_command(text);
}

namespace {

/// [-0-9a-zA-Z ().+*/?<>_]: the characters of a trainer's unquoted say (SAY_MESSAGE_SCAN_FORMAT).
bool say_char(char c) { return c == ' ' || c == '(' || c == ')' || detail::command_char(c); }

/// %15[^ ()]
bool mode_char(char c) {
  return c != ' ' && c != '(' && c != ')' && !std::isspace(static_cast<unsigned char>(c));
}

}  // namespace

void Server::trainer_command(std::string_view text) {
  Match& m = *match_;
  const auto name = detail::command_name(text);
  if (!name) {
    ++stats_.bad_commands;
    send_trainer("(error illegal_command_form)");
    return;
  }
  const std::string& com = *name;
  auto on_off = [&](std::string_view word, bool& flag, std::string_view ok_on, std::string_view ok_off) {
    Scan s(text);
    std::optional<std::string_view> mode;
    if (s.lit('(') && s.word(word)) {
      s.ws();
      mode = s.set(mode_char, 15);
    }
    if (!mode || (*mode != "on" && *mode != "off")) {
      ++stats_.bad_commands;
      send_trainer("(error illegal_command_form)");
      return;
    }
    flag = *mode == "on";
    send_trainer(flag ? ok_on : ok_off);
  };
  if (com == "start") {
    // Stadium::kickOff: only at the start of a half (time a multiple of half_time); players
    // recovered (normal time), ball to the centre, kick_off_l / kick_off_r by the half.
    const ServerParams& sp = options_.server;
    const int half = sp.half_time_cycles();
    const int normal = half * sp.nr_normal_halfs;
    const int extra = sp.extra_half_time * 1000 / sp.simulator_step;
    const Cycle t = m.time();
    if (half <= 0 || (t <= normal && t % half == 0) ||
        (t > normal && extra > 0 && (t - normal) % extra == 0)) {
      const int cur = t > normal ? t - normal : t;
      const int len = t > normal ? extra : half;
      const Side side = (len <= 0 || (cur / len) % 2 == 0) ? Side::Left : Side::Right;
      if (sp.nr_normal_halfs >= 0 && t < normal) m.recover_all_players();  // hear capacity too
      m.place_ball(Vec2{0.0, 0.0});
      m.change_mode(side == Side::Left ? PlayMode::KickOffLeft : PlayMode::KickOffRight);
      publish_events(true);
      assign_types_at_kick_off();
    }
    send_trainer("(ok start)");
  } else if (com == "change_mode") {
    Scan s(text);
    std::optional<std::string_view> mode;
    if (s.lit('(') && s.word("change_mode")) {
      s.ws();
      mode = s.set(detail::command_char);
    }
    if (!mode || !s.lit(')')) {
      ++stats_.bad_commands;
      send_trainer("(error illegal_command_form)");
      return;
    }
    const auto pm = play_mode_from_string(*mode);
    if (!pm || *pm == PlayMode::Null) {
      send_trainer("(error illegal_mode)");
      return;
    }
    m.change_mode(*pm);
    // rcssserver does not announce the after-goal modes (changePlayMode).
    if (*pm == PlayMode::AfterGoalLeft || *pm == PlayMode::AfterGoalRight) {
      for (RefereeEvent& e : m.take_events()) {
        if (e.mode) pending_modes_.push_back(*e.mode);
      }
    }
    publish_events(true);
    send_trainer("(ok change_mode)");
  } else if (com == "move") {
    trainer_move(text);
  } else if (com == "look") {
    send_trainer(serialize_global_view(m, true, static_cast<int>(trainer_ ? trainer_->version : 18.0),
                                       [this](PlayerId id) { return pointing_dir(id); }));
  } else if (com == "team_names") {
    std::string out = "(ok team_names";
    if (!m.team(Side::Left).name.empty()) out += fmt::format(" (team l {})", m.team(Side::Left).name);
    if (!m.team(Side::Right).name.empty()) out += fmt::format(" (team r {})", m.team(Side::Right).name);
    out += ")\n";  // rcssserver ends this reply with std::endl
    send_trainer(out);
  } else if (com == "recover") {
    for (PlayerState& p : m.players()) {
      if (!p.enabled) continue;
      p.stamina = options_.server.stamina_max;
      p.recovery = 1.0;
      p.effort =
          types_[static_cast<std::size_t>(std::clamp<int>(p.type_id, 0, static_cast<int>(types_.size()) - 1))]
              .effort_max;
      p.capacity = options_.server.stamina_capacity;
    }
    for (auto& c : clients_) c->hear_cap_our = c->hear_cap_opp = options_.server.hear_max;
    send_trainer("(ok recover)\n");
  } else if (com == "check_ball") {
    send_trainer(fmt::format("(ok check_ball {} {})", m.time(),
                             to_string(ball_position(options_.server, m.ball().pos))));
  } else if (com == "say") {
    // " ( %s %[-0-9a-zA-Z ().+*/?<>_]": the head word, then the raw rest; a trailing ')' is
    // chopped when the text fits say_coach_msg_size, else it is cut there.
    Scan s(text);
    std::optional<std::string_view> msg;
    if (s.lit('(') && s.nonspace()) {
      s.ws();
      msg = s.set(say_char, 8192);
    }
    if (!msg) {
      ++stats_.bad_commands;
      send_trainer("(error illegal_command_form)");
      return;
    }
    std::string said(*msg);
    const auto max = static_cast<std::size_t>(std::max(0, options_.server.say_coach_msg_size));
    if (said.size() > max)
      said.resize(max);
    else if (!said.empty() && said.back() == ')')
      said.pop_back();
    if (trainer_ && trainer_->ear) send_trainer(fmt::format("(hear {} referee \"{}\")", m.time(), said));
    trainer_says_.push_back(fmt::format("\"{}\"", said));
    send_trainer("(ok say)");
  } else if (com == "ear") {
    bool ear = trainer_ ? trainer_->ear : false;
    on_off("ear", ear, "(ok ear on)", "(ok ear off)");
    if (trainer_) trainer_->ear = ear;
  } else if (com == "eye") {
    bool eye = trainer_ ? trainer_->eye : false;
    on_off("eye", eye, "(ok eye on)", "(ok eye off)");
    if (trainer_) trainer_->eye = eye;
  } else if (com == "change_player_type") {
    trainer_change_player_type(text);
  } else if (com == "done") {
    if (trainer_) trainer_->done = true;
  } else if (com == "compression") {
    Scan s(text);
    std::optional<long> level;
    if (s.lit('(') && s.word("compression")) level = s.integer();
    if (!level || *level > 9) {
      ++stats_.bad_commands;
      send_trainer("(error illegal_command_form)");
      return;
    }
    // Replies are never compressed here: level 0 is what we do anyway.
    if (*level <= 0)
      send_trainer(fmt::format("(ok compression {})", *level));
    else
      send_trainer("(warning compression_unsupported)");
  } else {
    ++stats_.bad_commands;
    send_trainer("(error unknown_command)");
  }
}

void Server::trainer_move(std::string_view text) {
  // " ( move ( %127[^)] ) %lf %lf %lf %lf %lf ) ": n counts the conversions that succeeded.
  Match& m = *match_;
  Scan s(text);
  int n = 0;
  std::string obj;
  double v[5] = {0, 0, 0, 0, 0};
  if (s.lit('(') && s.word("move") && s.lit('(')) {
    s.ws();
    if (auto o = s.set([](char c) { return c != ')'; })) {
      obj = std::string(*o);
      n = 1;
      if (s.lit(')')) {
        for (double& x : v) {
          auto num = s.number();
          if (!num) break;
          x = *num;
          ++n;
        }
      }
    }
  }
  const bool has_nan = std::any_of(std::begin(v), std::end(v), [](double x) { return std::isnan(x); });
  if (n < 3 || has_nan) {
    ++stats_.bad_commands;
    send_trainer("(error illegal_object_form)");
    return;
  }
  const Vec2 pos{v[0], v[1]};
  if ("(" + obj + ")" == "(ball)") {
    if (n == 3 || n == 4) {
      m.place_ball(pos);  // the 4th number (a direction) is ignored
    } else if (n == 6) {
      m.place_ball(pos);
      m.ball().vel = Vec2{v[3], v[4]};  // not clamped to ball_speed_max (ball_roll_v5_unclamped)
    } else {
      ++stats_.bad_commands;
      send_trainer("(error illegal_command_form)");
      return;
    }
    send_trainer("(ok move)");
    return;
  }
  // PLAYER_NAME_FORMAT "(player %s %d)"
  std::optional<std::string_view> team;
  std::optional<long> unum;
  std::string name_buf = "(" + obj + ")";
  Scan pn(name_buf);
  if (pn.lit('(', false) && pn.word("player")) {
    team = pn.nonspace();
    if (team) unum = pn.integer();
  }
  if (!team || !unum || *unum < 1 || *unum > kMaxPlayers) {
    ++stats_.bad_commands;
    send_trainer("(error illegal_object_form)");
    return;
  }
  if (n == 5) {
    ++stats_.bad_commands;
    send_trainer("(error illegal_command_form)");
    return;
  }
  std::optional<Side> side;
  if (m.team(Side::Left).name == *team)
    side = Side::Left;
  else if (m.team(Side::Right).name == *team)
    side = Side::Right;
  if (side) {
    if (PlayerState* pl = m.player(PlayerId{*side, static_cast<Unum>(*unum)})) {
      // Stadium::movePlayer: body clamped to [minmoment, maxmoment]; velocity and accel kept
      // unless given; overlaps resolved at once.
      pl->pos = pos;
      if (n >= 4)
        pl->body = Angle::deg(std::clamp(v[2], options_.server.minmoment, options_.server.maxmoment));
      if (n == 6) pl->vel = Vec2{v[3], v[4]};
      m.resolve_collisions();
    }
  }
  // A team or player that does not exist still gets (ok move) (E2b.018, E2b.021).
  send_trainer("(ok move)");
}

void Server::trainer_change_player_type(std::string_view text) {
  // " ( change_player_type %127s %d %d ) "
  Scan s(text);
  std::optional<std::string_view> team;
  std::optional<long> unum, type;
  if (s.lit('(') && s.word("change_player_type")) {
    team = s.nonspace();
    if (team) unum = s.integer();
    if (unum) type = s.integer();
  }
  if (!type) {
    ++stats_.bad_commands;
    send_trainer("(error illegal_command_form)");
    return;
  }
  std::optional<Side> side;
  if (match_->team(Side::Left).name == *team) side = Side::Left;
  if (match_->team(Side::Right).name == *team) side = Side::Right;
  if (!side) {
    send_trainer("(warning no_team_found)");
    return;
  }
  if (*type < 0 || *type >= options_.player.player_types || *type >= static_cast<long>(types_.size())) {
    send_trainer("(error out_of_range_player_type)");
    return;
  }
  const PlayerId id{*side, static_cast<Unum>(*unum)};
  if (!match_->player(id)) {
    send_trainer("(warning no_such_player)");
    return;
  }
  substitute(id, static_cast<int>(*type));
  send_trainer(fmt::format("(ok change_player_type {} {} {})", *team, *unum, *type));
}

std::optional<double> Server::pointing_dir(PlayerId id) const {
  // VisualSenderCoachV8::calcPointDir: the global direction the arm points to [deg, rounded].
  for (const auto& c : clients_) {
    if (c->id != id || !c->sensor.point_target || c->sensor.arm_expires <= 0) continue;
    const PlayerState* p = match_->player(id);
    if (!p) return std::nullopt;
    const Vec2 d = *c->sensor.point_target - p->pos;
    return std::round(std::atan2(d.y, d.x) * 180.0 / M_PI);
  }
  return std::nullopt;
}

}  // namespace unison::server
