// The trainer of rcssserver 19: one command per datagram, read with rcssserver's sscanf formats
// so that every reply is the real server's (fixtures golden/errors/errors.txt E2a/E2b, the
// physics and referee recordings). Coordinates are global (left-team) ones.
#include "trainer_port.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "../game_log.hpp"
#include "../hearing.hpp"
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
/// " ( init ( version %lf ) ) ": a missing or unreadable version is protocol 3 (E2a.004).
constexpr double kDefaultTrainerVersion = 3.0;
/// Versions below 1 are refused (illegal_command_form).
constexpr double kMinTrainerVersion = 1.0;
/// The protocol a monitor's trainer commands are answered in (the look reply's form).
constexpr double kMonitorTrainerVersion = 18.0;
/// [characters] %127[^)]: the longest object name of a (move (OBJECT) ...).
constexpr std::size_t kObjectScanMax = 127;
/// [ms/s] server::extra_half_time is in seconds.
constexpr int kMsPerSecond = 1000;
}  // namespace

/// The connected trainer.
struct TrainerPort::Trainer {
  double version = kDefaultTrainerVersion;
  std::unique_ptr<net::Transport> socket;
  net::Endpoint peer;
  bool eye = false;
  bool ear = false;
  SynchWait wait;
};

TrainerPort::TrainerPort(const Options& options, Match& match, const std::vector<PlayerType>& types,
                         PlayerSessions& sessions, Hearing& hearing, GameLog& log, MatchControl& control,
                         const SocketFactory& new_socket, ServerStats& stats)
    : options_(options),
      match_(match),
      types_(types),
      sessions_(sessions),
      hearing_(hearing),
      log_(log),
      control_(control),
      new_socket_(new_socket),
      stats_(stats) {}

TrainerPort::~TrainerPort() = default;

net::Transport* TrainerPort::socket() const { return trainer_ ? trainer_->socket.get() : nullptr; }

bool TrainerPort::reachable() const { return trainer_ && trainer_->peer.port != 0; }

void TrainerPort::send(std::string_view text) {
  if (trainer_ && trainer_->socket && trainer_->peer.port != 0)
    send_message(*trainer_->socket, trainer_->peer, text);
}

void TrainerPort::illegal(std::string_view error) {
  ++stats_.bad_commands;
  send(error);
}

void TrainerPort::hear(std::string_view message) {
  if (trainer_ && trainer_->ear) send(message);
}

void TrainerPort::hear_referee(const RefereeEvent& e) {
  if (trainer_ && trainer_->ear && reachable()) send(fmt::format("(hear referee {} {})", e.time, e.message));
}

void TrainerPort::send_global_view(bool think) {
  if (!trainer_ || !trainer_->eye || !reachable()) return;
  send(serialize_global_view(match_, false, static_cast<int>(trainer_->version),
                             [this](PlayerId id) { return sessions_.pointing_dir(id); }));
  if (think) send("(think)");
}

bool TrainerPort::awaited() const { return trainer_ && trainer_->eye && reachable() && !trainer_->wait.done; }

bool TrainerPort::end_synch_cycle(int max_misses) {
  if (!trainer_ || !trainer_->wait.end_cycle(trainer_->eye, max_misses)) return false;
  trainer_->eye = false;
  return true;
}

void TrainerPort::handle_port(const net::Datagram& d) {
  auto reply = [&](std::string_view msg) { send_message(*port_, d.from, msg); };
  if (!options_.server.coach && !options_.server.coach_w_referee) {
    reply("(error connected_offline_coach_without_coach_mode)");
    return;
  }
  const auto admitted = admit_datagram(d, static_cast<std::size_t>(options_.mini.max_datagram), stats_);
  if (!admitted) return;
  const std::string_view text = admitted->text;
  if (trainer_) {
    // The registered trainer writing to 6001 is answered from its own port (E2b.051); anyone
    // else finds the place taken (E2a.008).
    if (trainer_->peer == d.from)
      send("(error only_init_allowed_on_init_port)");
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
    command("(start)");
    command(text);
    return;
  }
  double version = kDefaultTrainerVersion;
  Scan s(text);
  if (s.lit('(') && s.word("init") && s.lit('(') && s.word("version")) {
    if (auto v = s.number()) version = *v;
  }
  if (version < kMinTrainerVersion || std::isnan(version)) {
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
  send("(init ok)");
  if (version >= kVersionChangePlayerType) {
    send_parameters(options_, types_, params_version(version), [&](std::string_view m) { send(m); });
  }
}

void TrainerPort::handle(const net::Datagram& d) {
  // rcssserver 19 crashes on an oversized datagram here (E3h: 9000 bytes without NUL).
  const auto admitted = admit_datagram(d, static_cast<std::size_t>(options_.mini.max_datagram), stats_);
  if (!admitted) return;
  if (!admitted->nul_terminated && trainer_->version >= kVersionNulWarning)
    send("(warning message_not_null_terminated)");
  command(admitted->text);
}

std::vector<std::string> TrainerPort::command_for_monitor(std::string_view text) {
  // The replies go to a memory buffer: a socket-less trainer stands in for the real one.
  struct Collect final : net::Transport {
    std::vector<std::string>* out;
    explicit Collect(std::vector<std::string>* o) : out(o) {}
    Expected<void> send(const net::Endpoint&, std::string_view data) override {
      out->emplace_back(protocol::truncate_at_nul(data));
      return {};
    }
    std::optional<net::Datagram> try_receive() override { return std::nullopt; }
    std::optional<net::Datagram> receive(std::chrono::milliseconds) override { return std::nullopt; }
    [[nodiscard]] net::Endpoint local_endpoint() const override { return net::Endpoint{"monitor", 1}; }
    [[nodiscard]] net::TransportStats stats() const override { return {}; }
  };
  std::vector<std::string> replies;
  std::unique_ptr<Trainer> saved = std::move(trainer_);
  trainer_ = std::make_unique<Trainer>();
  trainer_->version = kMonitorTrainerVersion;
  trainer_->socket = std::make_unique<Collect>(&replies);
  trainer_->peer = net::Endpoint{"monitor", 1};
  command(text);
  trainer_ = std::move(saved);
  return replies;
}

void TrainerPort::command(std::string_view text) {
  Match& m = match_;
  const auto name = detail::command_name(text);
  if (!name) {
    illegal("(error illegal_command_form)");
    return;
  }
  const std::string& com = *name;
  auto on_off = [&](std::string_view word, bool& flag, std::string_view ok_on, std::string_view ok_off) {
    const auto on = read_on_off(text, word);
    if (!on) {
      illegal("(error illegal_command_form)");
      return;
    }
    flag = *on;
    send(flag ? ok_on : ok_off);
  };
  if (com == "start") {
    // Stadium::kickOff: only at the start of a half (time a multiple of half_time); players
    // recovered (normal time), ball to the centre, kick_off_l / kick_off_r by the half.
    const ServerParams& sp = options_.server;
    const int half = sp.half_time_cycles();
    const int normal = half * sp.nr_normal_halfs;
    const int extra = sp.extra_half_time * kMsPerSecond / sp.simulator_step;
    const Cycle t = m.time();
    if (half <= 0 || (t <= normal && t % half == 0) ||
        (t > normal && extra > 0 && (t - normal) % extra == 0)) {
      const int cur = t > normal ? t - normal : t;
      const int len = t > normal ? extra : half;
      const Side side = (len <= 0 || (cur / len) % 2 == 0) ? Side::Left : Side::Right;
      if (sp.nr_normal_halfs >= 0 && t < normal) m.recover_all_players();  // hear capacity too
      m.place_ball(Vec2{0.0, 0.0});
      m.change_mode(side == Side::Left ? PlayMode::KickOffLeft : PlayMode::KickOffRight);
      control_.publish_events(true);
      control_.assign_types_at_kick_off();
    }
    send("(ok start)");
  } else if (com == "change_mode") {
    Scan s(text);
    std::optional<std::string_view> mode;
    if (s.lit('(') && s.word("change_mode")) {
      s.ws();
      mode = s.set(detail::command_char);
    }
    if (!mode || !s.lit(')')) {
      illegal("(error illegal_command_form)");
      return;
    }
    const auto pm = play_mode_from_string(*mode);
    if (!pm || *pm == PlayMode::Null) {
      send("(error illegal_mode)");
      return;
    }
    m.change_mode(*pm);
    // rcssserver does not announce the after-goal modes (changePlayMode).
    if (*pm == PlayMode::AfterGoalLeft || *pm == PlayMode::AfterGoalRight) {
      for (RefereeEvent& e : m.take_events()) {
        if (e.mode) log_.mode_changed(*e.mode);
      }
    }
    control_.publish_events(true);
    send("(ok change_mode)");
  } else if (com == "move") {
    move(text);
  } else if (com == "look") {
    send(serialize_global_view(m, true,
                               static_cast<int>(trainer_ ? trainer_->version : kMonitorTrainerVersion),
                               [this](PlayerId id) { return sessions_.pointing_dir(id); }));
  } else if (com == "team_names") {
    send(team_names_reply(m));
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
    hearing_.refill_all();
    send("(ok recover)\n");
  } else if (com == "check_ball") {
    send(check_ball_reply(options_.server, m));
  } else if (com == "say") {
    // The head word, then the raw rest; a trailing ')' is chopped when the text fits
    // say_coach_msg_size, else it is cut there.
    const auto msg = read_unquoted_say(text);
    if (!msg) {
      illegal("(error illegal_command_form)");
      return;
    }
    const std::string said = fit_coach_say(*msg, options_.server.say_coach_msg_size);
    hear(fmt::format("(hear {} referee \"{}\")", m.time(), said));
    hearing_.trainer_said(fmt::format("\"{}\"", said));
    send("(ok say)");
  } else if (com == "ear") {
    bool ear = trainer_ ? trainer_->ear : false;
    on_off("ear", ear, "(ok ear on)", "(ok ear off)");
    if (trainer_) trainer_->ear = ear;
  } else if (com == "eye") {
    bool eye = trainer_ ? trainer_->eye : false;
    on_off("eye", eye, "(ok eye on)", "(ok eye off)");
    if (trainer_) trainer_->eye = eye;
  } else if (com == "change_player_type") {
    change_player_type(text);
  } else if (com == "done") {
    if (trainer_) trainer_->wait.done = true;
  } else if (com == "compression") {
    const auto level = read_compression(text);
    if (!level) {
      illegal("(error illegal_command_form)");
      return;
    }
    send(compression_reply(*level));  // replies are never compressed here
  } else {
    illegal("(error unknown_command)");
  }
}

void TrainerPort::move(std::string_view text) {
  // " ( move ( %127[^)] ) %lf %lf %lf %lf %lf ) ": n counts the conversions that succeeded.
  Match& m = match_;
  Scan s(text);
  int n = 0;
  std::string obj;
  double v[5] = {0, 0, 0, 0, 0};
  if (s.lit('(') && s.word("move") && s.lit('(')) {
    s.ws();
    if (auto o = s.set([](char c) { return c != ')'; }, kObjectScanMax)) {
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
    illegal("(error illegal_object_form)");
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
      illegal("(error illegal_command_form)");
      return;
    }
    send("(ok move)");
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
    illegal("(error illegal_object_form)");
    return;
  }
  if (n == 5) {
    illegal("(error illegal_command_form)");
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
  send("(ok move)");
}

void TrainerPort::change_player_type(std::string_view text) {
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
    illegal("(error illegal_command_form)");
    return;
  }
  std::optional<Side> side;
  if (match_.team(Side::Left).name == *team) side = Side::Left;
  if (match_.team(Side::Right).name == *team) side = Side::Right;
  if (!side) {
    send("(warning no_team_found)");
    return;
  }
  if (*type < 0 || *type >= options_.player.player_types || *type >= static_cast<long>(types_.size())) {
    send("(error out_of_range_player_type)");
    return;
  }
  const PlayerId id{*side, static_cast<Unum>(*unum)};
  if (!match_.player(id)) {
    send("(warning no_such_player)");
    return;
  }
  control_.substitute(id, static_cast<int>(*type));
  send(fmt::format("(ok change_player_type {} {} {})", *team, *unum, *type));
}

}  // namespace unison::server
