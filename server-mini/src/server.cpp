#include "unison/server/server.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <thread>

#include "coach/scan.hpp"
#include "server_internal.hpp"
#include "unison/protocol/monitor.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/player_types.hpp"

namespace unison::server {

namespace {

std::uint64_t clock_seed() {
  return static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch().count());
}

/// rcssserver's say character set (player.cpp say): [-0-9a-zA-Z ().+*/?<>_], the command-name
/// set plus the space and the parentheses.
bool say_char_ok(char c) { return detail::command_char(c) || c == ' ' || c == '(' || c == ')'; }

/// The top-level (...) groups of a datagram, so that the commands before a bad one still run
/// (rcssserver executes each command as it parses it). nullopt when text outside parentheses
/// or unbalanced parentheses make the datagram unreadable from that point; the groups read so
/// far are returned in `groups` anyway.
bool split_commands(std::string_view text, std::vector<std::string_view>& groups) {
  std::size_t i = 0;
  bool in_quote = false;
  while (i < text.size()) {
    const char c = text[i];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    if (c != '(') return false;
    int depth = 0;
    std::size_t j = i;
    for (; j < text.size(); ++j) {
      const char d = text[j];
      if (d == '"') in_quote = !in_quote;
      if (in_quote) continue;
      if (d == '(') ++depth;
      if (d == ')' && --depth == 0) break;
    }
    if (j >= text.size()) return false;
    groups.push_back(text.substr(i, j - i + 1));
    i = j + 1;
  }
  return true;
}

/// The rcg state bits of a player (rcssserver Player::state): a disabled player keeps only its
/// cards and the DISCARD mark; FOUL_CHARGED while frozen by a foul (v14, Match::foul_charged_shown).
std::uint32_t show_state(const PlayerState& p, const Discipline& d, bool foul_charged) {
  namespace ps = protocol::player_state;
  std::uint32_t cards = 0;
  if (d.cards >= 2)
    cards = ps::kRedCard;
  else if (d.cards == 1)
    cards = ps::kYellowCard;
  if (d.discarded) cards |= ps::kDiscard;
  if (!p.enabled) return cards;
  std::uint32_t s = ps::kStand | cards;
  if (p.goalie) s |= ps::kGoalie;
  if (p.last.kicked) s |= ps::kKick;
  if (p.last.kick_failed) s |= ps::kKickFault;
  if (p.last.catch_attempted && !p.last.catch_failed) s |= ps::kCatch;
  if (p.last.catch_failed) s |= ps::kCatchFault;
  if (p.last.tackled || p.tackle_cycles > 0) s |= ps::kTackle;
  if (p.last.tackle_failed) s |= ps::kTackleFault;
  if (foul_charged) s |= ps::kFoulCharged;
  if (p.collided_ball) s |= ps::kBallCollide;
  if (p.collided_player) s |= ps::kPlayerCollide;
  if (p.collided_post) s |= ps::kPostCollide;
  return s;
}

std::string date_prefix(const std::string& format, std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  localtime_r(&tt, &tm);
  char buf[128];
  const std::size_t n = std::strftime(buf, sizeof buf, format.c_str(), &tm);
  return std::string(buf, n);
}

}  // namespace

namespace detail {
bool is_binary(std::string_view s) {
  for (char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (u >= 0x7f) return true;
    if (u < 0x20 && u != '\t' && u != '\n' && u != '\r') return true;
  }
  return false;
}
}  // namespace detail
using detail::is_binary;

/// "Left_S-vs-Right_S" ("Left_S" alone when no right team connected).
std::string teams_stem(const Match& m) {
  const TeamState& l = m.team(Side::Left);
  const TeamState& r = m.team(Side::Right);
  const std::string ln = l.name.empty() ? "null" : l.name;
  if (r.name.empty()) return fmt::format("{}_{}", ln, l.score);
  return fmt::format("{}_{}-vs-{}_{}", ln, l.score, r.name, r.score);
}

std::string log_stem(const ServerParams& sp, std::chrono::system_clock::time_point start, const Match& m,
                     bool text_log) {
  const bool fixed = text_log ? sp.text_log_fixed : sp.game_log_fixed;
  if (fixed) return text_log ? sp.text_log_fixed_name : sp.game_log_fixed_name;
  const bool dated = text_log ? sp.text_log_dated : sp.game_log_dated;
  return (dated ? date_prefix(sp.log_date_format, start) : std::string{}) + teams_stem(m);
}

Server::Server(const Options& options, std::unique_ptr<net::Transport> player_port, SocketFactory new_socket,
               const Clock& clock)
    : options_(options),
      clock_(clock),
      init_port_(std::move(player_port)),
      new_socket_(std::move(new_socket)),
      seed_(options.mini.seed >= 0 ? static_cast<std::uint64_t>(options.mini.seed) : clock_seed()),
      match_rng_(seed_),
      sensor_rng_(seed_ ^ 0x5e5503u),
      fault_rng_(seed_ ^ 0xfa017u) {
  // rcssserver reports the seed it actually used in (player_param (random_seed N)), also when it
  // drew one itself (fixtures: random_seed 1797140429); so do we.
  if (options_.player.random_seed < 0)
    options_.player.random_seed = static_cast<int>((seed_ ^ 0x7e7e5u) & 0x7fffffffu);
  types_ = generate_player_types(options_.server, options_.player,
                                 static_cast<std::uint64_t>(options_.player.random_seed));
  match_ = std::make_unique<Match>(options_.server, match_rng_, types_);
  // rcssserver Stadium::init: in coach mode without coach_w_referee all referees are deleted
  // (nothing reacts to goals, the ball leaving the field, time ...): the trainer runs the game.
  if (!options_.server.coach || options_.server.coach_w_referee) match_->add_default_rules();
  if (options_.mini.comm_breakdown_every > 0.0)
    next_breakdown_ = static_cast<Cycle>(
        std::lround(options_.mini.comm_breakdown_every * 1000.0 / options_.server.simulator_step));
}

Server::~Server() { (void)close_logs(); }

void Server::set_coach_port(std::unique_ptr<net::Transport> port) { coach_port_ = std::move(port); }
void Server::set_trainer_port(std::unique_ptr<net::Transport> port) { trainer_port_ = std::move(port); }

int Server::connected_players() const {
  return static_cast<int>(
      std::count_if(clients_.begin(), clients_.end(), [](const auto& c) { return c->connected; }));
}

const SensorState* Server::sensor_state(PlayerId id) const {
  for (const auto& c : clients_)
    if (c->id == id && c->connected) return &c->sensor;
  return nullptr;
}

Server::Client* Server::client_at(const net::Endpoint& e) {
  for (auto& c : clients_)
    if (c->peer == e && c->connected) return c.get();
  return nullptr;
}

// ---------------------------------------------------------------- sending

void Server::send(net::Transport& t, const net::Endpoint& to, std::string_view text) {
  // rcssserver sends every message NUL-terminated.
  std::string buf;
  buf.reserve(text.size() + 1);
  buf.append(text);
  buf.push_back('\0');
  (void)t.send(to, buf);  // UDP: a failed send is counted by the transport, never fatal
}

void Server::send(Client& c, std::string_view text) {
  if (!c.connected) return;
  if (c.hold) {
    // Composed now, sent by flush(): the message buffers are reused from cycle to cycle and
    // already carry rcssserver's trailing NUL.
    if (c.outbox_n == c.outbox.size()) c.outbox.emplace_back();
    std::string& b = c.outbox[c.outbox_n++];
    b.assign(text);
    b.push_back('\0');
    return;
  }
  send(*c.socket, c.peer, text);
}

void Server::flush(Client& c) {
  c.hold = false;
  // One burst (UDP: one sendmmsg): the client finds all of its messages queued when it wakes;
  // sent one by one, the woken client often preempted the server after the first sendto, read
  // that datagram alone, slept again and was woken once more per datagram.
  if (c.connected && c.outbox_n > 0)
    (void)c.socket->send_burst(c.peer, std::span<const std::string>(c.outbox.data(), c.outbox_n));
  c.outbox_n = 0;  // UDP: failures are counted by the transport, never fatal
}

void Server::send_init_params(Client& c) {
  const int pversion = c.sensor.version >= 19 ? 19 : 18;
  send(c, protocol::serialize(options_.server, pversion));
  send(c, protocol::serialize(options_.player));
  for (const PlayerType& t : types_) send(c, protocol::serialize(t, pversion));
}

// ---------------------------------------------------------------- logs

Expected<void> Server::open_logs(std::chrono::system_clock::time_point start) {
  start_time_ = start;
  const ServerParams& sp = options_.server;
  std::error_code ec;
  if (sp.game_logging) {
    rcg_dir_ = sp.game_log_dir;
    std::filesystem::create_directories(rcg_dir_, ec);
    log_suffix_rcg_ = sp.game_log_compression > 0 ? ".rcg.gz" : ".rcg";
    rcg_tmp_path_ = (std::filesystem::path(rcg_dir_) / ("incomplete" + log_suffix_rcg_)).string();
    logio::RcgWriterOptions wo;
    wo.version = sp.game_log_version == 5 ? 5 : 6;
    wo.compression = sp.game_log_compression > 0 ? logio::Compression::Gzip : logio::Compression::None;
    if (sp.game_log_compression > 0) wo.gzip_level = std::clamp(sp.game_log_compression, 1, 9);
    auto w = logio::RcgWriter::open(rcg_tmp_path_, wo);
    if (!w) return unexpected(w.error());
    rcg_.emplace(std::move(*w));
    auto r = rcg_->write_server_param(protocol::serialize(sp, kParamsForMonitor));
    if (r) r = rcg_->write_player_param(protocol::serialize(options_.player));
    for (const PlayerType& t : types_)
      if (r) r = rcg_->write_player_type(protocol::serialize(t, kParamsForMonitor));
    if (!r) return unexpected(r.error());
  }
  if (sp.text_logging) {
    rcl_dir_ = sp.text_log_dir;
    std::filesystem::create_directories(rcl_dir_, ec);
    log_suffix_rcl_ = sp.text_log_compression > 0 ? ".rcl.gz" : ".rcl";
    rcl_tmp_path_ = (std::filesystem::path(rcl_dir_) / ("incomplete" + log_suffix_rcl_)).string();
    auto w = logio::RclWriter::open(
        rcl_tmp_path_, sp.text_log_compression > 0 ? logio::Compression::Gzip : logio::Compression::None);
    if (!w) return unexpected(w.error());
    rcl_.emplace(std::move(*w));
  }
  return {};
}

Expected<std::string> Server::close_logs() {
  if (logs_closed_) return std::string{};
  logs_closed_ = true;
  std::string final_rcg;
  const Match& m = *match_;
  if (rcg_) {
    const std::string result =
        fmt::format("(result {} {})", date_prefix("%Y%m%d%H%M", start_time_), teams_stem(m));
    auto r = rcg_->write_msg(protocol::MsgRecord{m.time(), 1, result});
    protocol::TeamRecord tr;
    tr.time = m.time();
    tr.teams.left = m.team(Side::Left).name.empty() ? "null" : m.team(Side::Left).name;
    tr.teams.right = m.team(Side::Right).name.empty() ? "null" : m.team(Side::Right).name;
    tr.teams.score_l = m.team(Side::Left).score;
    tr.teams.score_r = m.team(Side::Right).score;
    if (r) r = rcg_->write_team(tr);
    auto c = rcg_->close();
    rcg_.reset();
    if (!r) return unexpected(r.error());
    if (!c) return unexpected(c.error());
    final_rcg = (std::filesystem::path(rcg_dir_) /
                 (log_stem(options_.server, start_time_, m, false) + log_suffix_rcg_))
                    .string();
    std::error_code ec;
    std::filesystem::rename(rcg_tmp_path_, final_rcg, ec);
    if (ec)
      return unexpected(fmt::format("cannot rename {} to {}: {}", rcg_tmp_path_, final_rcg, ec.message()));
  }
  if (rcl_) {
    auto c = rcl_->close();
    rcl_.reset();
    if (!c) return unexpected(c.error());
    const std::string final_rcl = (std::filesystem::path(rcl_dir_) /
                                   (log_stem(options_.server, start_time_, m, true) + log_suffix_rcl_))
                                      .string();
    std::error_code ec;
    std::filesystem::rename(rcl_tmp_path_, final_rcl, ec);
    if (ec)
      return unexpected(fmt::format("cannot rename {} to {}: {}", rcl_tmp_path_, final_rcl, ec.message()));
  }
  return final_rcg;
}

void Server::log_recv(const Client& c, std::string_view text) {
  if (!rcl_) return;
  logio::RclRecord r;
  r.time = match_->time();
  r.stime = match_->stoppage();
  r.kind = logio::RclKind::Recv;
  r.sender = logio::RclSender::Player;
  r.team = c.team;
  r.unum = c.id.unum;
  r.message = std::string(text);
  (void)rcl_->write(r);
}

void Server::write_show() {
  if (!rcg_) return;
  const Match& m = *match_;
  if (!pending_modes_.empty()) {
    // Only the latest change since the last show is written, with the show's time (rcssserver:
    // "(playmode 1 kick_off_l)", and at half time only "(playmode 3001 kick_off_r)").
    if (!last_mode_written_ || *last_mode_written_ != pending_modes_.back()) {
      (void)rcg_->write_playmode(protocol::PlaymodeRecord{m.time(), pending_modes_.back()});
      last_mode_written_ = pending_modes_.back();
    }
    pending_modes_.clear();
  }
  const protocol::TeamScores ts = team_scores();
  if (!last_team_written_ || !(*last_team_written_ == ts)) {
    (void)rcg_->write_team(protocol::TeamRecord{m.time(), ts});
    last_team_written_ = ts;
  }
  (void)rcg_->write_show(build_show());
}

protocol::TeamScores Server::team_scores() const {
  const Match& m = *match_;
  protocol::TeamScores ts;
  ts.left = m.team(Side::Left).name.empty() ? "null" : m.team(Side::Left).name;
  ts.right = m.team(Side::Right).name.empty() ? "null" : m.team(Side::Right).name;
  ts.score_l = m.team(Side::Left).score;
  ts.score_r = m.team(Side::Right).score;
  return ts;
}

protocol::ShowRecord Server::build_show() const {
  const Match& m = *match_;
  protocol::ShowRecord show;
  show.time = m.time();
  show.ball = {m.ball().pos.x, m.ball().pos.y, m.ball().vel.x, m.ball().vel.y};
  std::vector<const PlayerState*> order;
  for (const auto& p : m.players()) order.push_back(&p);
  std::sort(order.begin(), order.end(), [](const PlayerState* a, const PlayerState* b) {
    if (a->id.side != b->id.side) return a->id.side == Side::Left;
    return a->id.unum < b->id.unum;
  });
  for (const PlayerState* p : order) {
    protocol::ShowPlayer sp;
    sp.id = p->id;
    sp.type = p->type_id;
    sp.state = show_state(*p, m.discipline(p->id), m.foul_charged_shown(p->id));
    sp.x = p->pos.x;
    sp.y = p->pos.y;
    sp.vx = p->vel.x;
    sp.vy = p->vel.y;
    sp.body = p->body.deg();
    sp.neck = p->neck.deg();
    const SensorState* s = nullptr;
    for (const auto& c : clients_)
      if (c->id == p->id) s = &c->sensor;
    SensorState none;
    if (!s) s = &none;
    if (s->point_target && s->arm_expires > 0)
      sp.point = protocol::ShowPoint{s->point_target->x, s->point_target->y};
    sp.high_quality = s->quality == ViewQuality::High;
    sp.view_width = view_width_deg(*s);
    sp.focus_point = protocol::ShowFocusPoint{s->focus_dist, s->focus_dir};
    sp.stamina = p->stamina;
    sp.effort = p->effort;
    sp.recovery = p->recovery;
    sp.capacity = p->capacity;
    sp.focus = s->attention;
    sp.counts.kick = p->counts.kick;
    sp.counts.dash = p->counts.dash;
    sp.counts.turn = p->counts.turn;
    sp.counts.catch_ = p->counts.catch_;
    sp.counts.move = p->counts.move;
    sp.counts.turn_neck = p->counts.turn_neck;
    sp.counts.change_view = s->change_view;
    sp.counts.say = s->say;
    sp.counts.tackle = p->counts.tackle;
    sp.counts.pointto = s->pointto;
    sp.counts.attentionto = s->attentionto;
    sp.counts.change_focus = s->change_focus;
    show.players.push_back(sp);
  }
  return show;
}

// ---------------------------------------------------------------- receiving

int Server::poll() {
  int handled = 0;
  // Right after a wait_for_datagrams that polled every socket, only the sockets it found
  // readable (and any it could not poll) are read, once: a synch cycle wakes ~22 times for the
  // (done)s, and reading all ~25 sockets until a round finds nothing cost ~50 failing recvfrom
  // calls per wake-up. Anything that arrived since is found by the next wait at once. Without
  // that hint (a poll() of its own), every socket is read until a round finds nothing.
  const bool hinted = ready_hint_;
  ready_hint_ = false;
  auto is_ready = [&](const net::Transport* t) {
    if (!hinted) return true;
    const auto it = std::find(wait_list_.begin(), wait_list_.end(), t);
    return it == wait_list_.end() || ready_[static_cast<std::size_t>(it - wait_list_.begin())] != 0;
  };
  for (;;) {
    bool any = false;
    // Reads every datagram waiting on one socket and hands each to its handler.
    auto drain = [&](auto& socket, auto&& handle) {
      if (!is_ready(socket.get())) return;
      while (auto d = socket->try_receive()) {
        ++handled;
        any = true;
        handle(*d);
        // After a wait, one datagram per readable socket: a (done) comes alone, and the
        // level-triggered wait reports a socket with more at once (no failing read per socket).
        if (hinted) break;
      }
    };
    drain(init_port_, [&](const net::Datagram& d) { handle_init_port(d); });
    // Index loop: handling may add clients (never removes them).
    for (std::size_t i = 0; i < clients_.size(); ++i) {
      Client& c = *clients_[i];
      drain(c.socket, [&](const net::Datagram& d) { handle_client(c, d); });
    }
    if (coach_port_) {
      drain(coach_port_, [&](const net::Datagram& d) { handle_coach_port(d); });
    }
    for (std::size_t i = 0; i < monitors_.size(); ++i) {
      Monitor& mon = *monitors_[i];
      drain(mon.socket, [&](const net::Datagram& d) { handle_monitor(mon, d); });
    }
    for (std::size_t i = 0; i < coaches_.size(); ++i) {
      Coach& co = *coaches_[i];
      drain(co.socket, [&](const net::Datagram& d) { handle_coach(co, d); });
    }
    if (trainer_port_) {
      drain(trainer_port_, [&](const net::Datagram& d) { handle_trainer_port(d); });
    }
    if (trainer_ && trainer_->socket) {
      drain(trainer_->socket, [&](const net::Datagram& d) { handle_trainer(d); });
    }
    if (!any || hinted) break;
  }
  return handled;
}

void Server::wait_for_datagrams(Clock::TimePoint until) {
  // The server wakes as soon as a client speaks and spends no system time while it waits. At most 20 ms, so
  // that a clock that does not advance (tests) or a signal never blocks the loop for long.
  wait_list_.clear();
  wait_list_.push_back(init_port_.get());
  for (const auto& c : clients_) wait_list_.push_back(c->socket.get());
  wait_list_.push_back(coach_port_.get());
  for (const auto& mon : monitors_) wait_list_.push_back(mon->socket.get());
  for (const auto& co : coaches_) wait_list_.push_back(co->socket.get());
  wait_list_.push_back(trainer_port_.get());
  if (trainer_) wait_list_.push_back(trainer_->socket.get());
  const auto left = std::chrono::duration_cast<std::chrono::microseconds>(until - clock_.now());
  auto timeout = std::clamp(left, std::chrono::microseconds{0}, std::chrono::microseconds{20000});
  // One epoll set over the sockets, kept from wake to wake (net::ReadySet): a wake-up costs
  // O(readable sockets), and the readable ones are kept for the next poll().
  const auto ready = ready_set_.wait(wait_list_, timeout);
  ready_.assign(ready.begin(), ready.end());
  ready_hint_ = ready_set_.selective();
}

void Server::handle_init_port(const net::Datagram& d) {
  ++stats_.datagrams;
  if (d.data.size() > static_cast<std::size_t>(options_.mini.max_datagram)) {
    ++stats_.dropped_oversized;
    return;
  }
  const std::string_view text = protocol::truncate_at_nul(d.data);
  if (is_binary(text)) {
    ++stats_.dropped_binary;
    return;
  }
  // A connected client writing to the init port is answered from its own port (rcssserver).
  if (Client* c = client_at(d.from)) {
    send(*c, "(error only_init_allowed_on_init_port)");
    return;
  }
  auto error = [&](std::string_view token) {
    send(*init_port_, d.from,
         protocol::to_string(protocol::ServerMessage{protocol::ErrorMsg{std::string(token)}}));
  };
  if (text.starts_with("(dispinit")) {
    // A monitor (rcssserver parseMonitorInit): no init reply; the parameters, then a show every
    // step from a port of its own.
    auto v = protocol::parse_dispinit(text);
    if (!v) {
      error("unknown_command");  // errors.txt E1.014: (dispinit version abc)
      return;
    }
    auto sock = new_socket_();
    if (!sock) return;
    auto mon = std::make_unique<Monitor>();
    mon->version = *v;
    mon->peer = d.from;
    mon->socket = std::move(*sock);
    send(*mon->socket, mon->peer, protocol::serialize(options_.server, kParamsForMonitor));
    send(*mon->socket, mon->peer, protocol::serialize(options_.player));
    for (const PlayerType& t : types_)
      send(*mon->socket, mon->peer, protocol::serialize(t, kParamsForMonitor));
    monitors_.push_back(std::move(mon));
    return;
  }
  if (auto rc = parse_reconnect(text)) {
    if (!rc->unum) error("illegal_command_form");
    auto id = registry_.reconnect(*rc, match_->mode());
    if (!id) {
      error(id.error().message);
      return;
    }
    if (match_->has_red_card(*id)) {
      error("red_carded_player");  // Stadium::reconnectPlayer
      return;
    }
    for (auto& c : clients_) {
      if (c->id != *id) continue;
      auto sock = new_socket_();
      if (!sock) {
        error("socket_open_failed");
        return;
      }
      c->socket = std::move(*sock);
      c->peer = d.from;
      c->connected = true;
      c->misses = 0;
      if (PlayerState* p = match_->player(*id)) p->enabled = true;
      send(*c, fmt::format("(reconnect {} {})", side_char(id->side), to_string(match_->mode())));
      send_init_params(*c);
      log_recv(*c, text);
      return;
    }
    error("no_such_team_or_player");
    return;
  }
  auto req = parse_player_init(text);
  if (!req) {
    error(req.error().message);
    return;
  }
  auto joined = registry_.join(*req);
  if (!joined) {
    error(joined.error().message);
    return;
  }
  auto sock = new_socket_();
  if (!sock) {
    error("connection_failed");
    return;
  }
  auto c = std::make_unique<Client>();
  c->id = joined->id;
  c->goalie = joined->goalie;
  c->team = req->team;
  c->socket = std::move(*sock);
  c->peer = d.from;
  c->sensor.version = static_cast<int>(req->version);
  c->hear_cap_our = c->hear_cap_opp = options_.server.hear_max;
  TeamState& ts = match_->team(c->id.side);
  if (ts.name.empty()) ts.name = req->team;
  PlayerState& p = match_->add_player(c->id, c->goalie);
  // rcssserver: left players face the opponent goal (body 0 in the global frame), right players
  // start with body 0 too (facing their own goal; SPEC §0.1).
  p.body = Angle{};
  Client& ref = *c;
  clients_.push_back(std::move(c));
  std::sort(clients_.begin(), clients_.end(), [](const auto& a, const auto& b) {
    if (a->id.side != b->id.side) return a->id.side == Side::Left;
    return a->id.unum < b->id.unum;
  });
  send(ref, fmt::format("(init {} {} {})", side_char(ref.id.side), ref.id.unum, to_string(match_->mode())));
  send_init_params(ref);
  TypeBook& book = books_[ref.id.side == Side::Left ? 0 : 1];
  book.add_player(ref.id.unum);
  // InitSenderPlayer::sendChangedPlayers: the substitutions made so far (teammates with type).
  if (ref.sensor.version >= 7) {
    for (const PlayerState& q : match_->players()) {
      if (q.id == ref.id || !type_book(q.id.side).substituted(q.id.unum)) continue;
      if (q.id.side == ref.id.side)
        send(ref, fmt::format("(change_player_type {} {})", q.id.unum, q.type_id));
      else
        send(ref, fmt::format("(change_player_type {})", q.id.unum));
    }
  }
  if (ref.sensor.version >= 18) {
    ref.sensor.synch_see = true;  // Player::initObservationMode: v18+ are always synch_see
    send(ref, "(ok synch_see)");
  }
  log_recv(ref, text);
}

void Server::handle_client(Client& c, const net::Datagram& d) {
  ++stats_.datagrams;
  if (!c.connected) return;  // after (bye): ignored, as rcssserver
  if (d.data.size() > static_cast<std::size_t>(options_.mini.max_datagram)) {
    ++stats_.dropped_oversized;
    return;
  }
  const bool nul_terminated = d.data.find('\0') != std::string::npos;
  const std::string_view text = protocol::truncate_at_nul(d.data);
  if (is_binary(text)) {
    ++stats_.dropped_binary;
    return;
  }
  c.misses = 0;
  if (!nul_terminated && c.sensor.version >= 8) send(c, "(warning message_not_null_terminated)");
  log_recv(c, text);
  auto bad = [&] {
    ++stats_.bad_commands;
    send(c, "(error illegal_command_form)");
  };
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    bad();  // empty (e.g. a NUL first): rcssserver's parser fails on it
    return;
  }
  if (auto all = protocol::parse_player_commands(text, c.sensor.version)) {
    for (const auto& cmd : *all) dispatch(c, cmd);
    return;
  }
  // Execute the commands before the first bad one, then answer the error (rcssserver parses
  // and executes left to right and stops at the first error).
  std::vector<std::string_view> groups;
  const bool readable = split_commands(text, groups);
  for (std::string_view g : groups) {
    auto one = protocol::parse_player_commands(g, c.sensor.version);
    if (!one) {
      // long_kick is parsed by rcssserver but disabled: no reply.
      if (g.starts_with("(long_kick")) continue;
      bad();
      return;
    }
    for (const auto& cmd : *one) dispatch(c, cmd);
  }
  if (!readable || groups.empty()) bad();
}

void Server::dispatch(Client& c, const protocol::PlayerCommand& cmd) {
  // In synch mode the cycle's commands wait for the end of the cycle; (done) counts at once.
  if (options_.server.synch_mode) {
    if (std::holds_alternative<protocol::Done>(cmd))
      c.done = true;
    else
      c.queued.push_back(cmd);
    return;
  }
  execute(c, cmd);
}

void Server::execute_queued() {
  // clients_ is kept sorted by PlayerId (l1..l11, r1..r11): a fixed order of application, where
  // rcssserver applies commands in arrival order.
  for (auto& c : clients_) {
    std::vector<protocol::PlayerCommand> cmds;
    cmds.swap(c->queued);
    for (const auto& cmd : cmds) execute(*c, cmd);
  }
}

void Server::execute(Client& c, const protocol::PlayerCommand& cmd) {
  Match& m = *match_;
  const ServerParams& sp = options_.server;
  SensorState& s = c.sensor;
  PlayerState* p = m.player(c.id);
  if (!p || m.discipline(c.id).discarded) return;  // sent off: the rest of its commands is lost
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, Dash> || std::is_same_v<T, Turn> || std::is_same_v<T, Kick> ||
                      std::is_same_v<T, Tackle> || std::is_same_v<T, Catch> || std::is_same_v<T, Move>) {
          const sim::CommandOutcome out = m.apply_command(c.id, BodyCommand{x});
          if constexpr (std::is_same_v<T, Move>) {
            if (out.move) {
              if (out.move->too_many_moves) send(c, "(error too_many_moves)");
              if (out.move->to_opponent_field) send(c, "(warning moving_to_opponent_field)");
              if (out.move->moved && m.mode() == PlayMode::BeforeKickOff) m.resolve_collisions();
            }
          }
        } else if constexpr (std::is_same_v<T, TurnNeck>) {
          m.apply_command(c.id, x);
        } else if constexpr (std::is_same_v<T, protocol::Say>) {
          for (char ch : x.message)
            if (!say_char_ok(ch)) {
              ++stats_.bad_commands;
              send(c, "(error illegal_command_form)");
              return;
            }
          if (static_cast<int>(x.message.size()) > sp.say_msg_size) return;  // silently dropped
          ++s.say;
          ++stats_.says;
          says_.push_back(Say{c.id, p->pos, x.message});
          observers_hear_say(c, x.message);
        } else if constexpr (std::is_same_v<T, protocol::ChangeView>) {
          // In synch_see mode a (change_view W low) is ignored as a whole: neither the width
          // nor the change_view count change (Player::change_view; errors.txt E1.069,
          // golden/sensors cycle 350).
          if (s.synch_see && x.quality == ViewQuality::Low) return;
          s.width = x.width;
          if (!s.synch_see && x.quality) s.quality = *x.quality;
          ++s.change_view;
          const double half = view_width_deg(s) / 2.0;
          s.focus_dir = std::clamp(s.focus_dir, -half, half);
        } else if constexpr (std::is_same_v<T, protocol::ChangeFocus>) {
          if (s.version < 18) return;
          const double half = view_width_deg(s) / 2.0;
          s.focus_dist = std::clamp(s.focus_dist + x.dist, 0.0, 40.0);
          s.focus_dir = std::clamp(s.focus_dir + x.dir, -half, half);
          ++s.change_focus;
        } else if constexpr (std::is_same_v<T, protocol::AttentionTo>) {
          if (!x.team) {
            s.attention.reset();
            ++s.attentionto;
            return;
          }
          Side side = Side::Neutral;
          const std::string& t = *x.team;
          if (t == "our")
            side = c.id.side;
          else if (t == "opp")
            side = opposite(c.id.side);
          else if (t == "l")
            side = Side::Left;
          else if (t == "r")
            side = Side::Right;
          else if (auto sd = registry_.side_of(t))
            side = *sd;
          if (side == Side::Neutral) return;  // unknown team: ignored without a reply
          const PlayerId target{side, x.unum};
          if (target == c.id || !m.player(target)) return;  // no such player: ignored
          s.attention = target;
          ++s.attentionto;
        } else if constexpr (std::is_same_v<T, protocol::PointTo>) {
          if (!x.dist) {
            s.arm_expires = 0;
            s.point_target.reset();
            ++s.pointto;
            return;
          }
          if (s.arm_movable > 0) return;
          s.point_target = p->pos + Vec2::polar(*x.dist, p->body + p->neck + Angle::deg(x.dir));
          s.arm_movable = sp.point_to_ban;
          s.arm_expires = sp.point_to_duration;
          ++s.pointto;
        } else if constexpr (std::is_same_v<T, protocol::SenseBodyRequest>) {
          send(c, protocol::to_string(protocol::ServerMessage{make_sense_body(m, *p, s)}));
        } else if constexpr (std::is_same_v<T, protocol::ScoreRequest>) {
          send(c, fmt::format("(score {} {} {})", m.time(), m.team(c.id.side).score,
                              m.team(opposite(c.id.side)).score));
        } else if constexpr (std::is_same_v<T, protocol::Done>) {
          c.done = true;
        } else if constexpr (std::is_same_v<T, protocol::Ear>) {
          if (!x.parenthesized) {  // the coach form (ear on) is an error from a player
            ++stats_.bad_commands;
            send(c, "(error illegal_command_form)");
            return;
          }
          const bool partial = x.mode && *x.mode == "partial";
          auto set = [&](bool our) {
            (our ? c.ear_our : c.ear_opp) = x.on;
            if (x.on) (our ? c.partial_our : c.partial_opp) = partial;
          };
          if (!x.team) {
            set(true);
            set(false);
          } else {
            const std::string& t = *x.team;
            const bool our = t == "our" || (t == "l" && c.id.side == Side::Left) ||
                             (t == "r" && c.id.side == Side::Right) || t == c.team;
            set(our);
          }
        } else if constexpr (std::is_same_v<T, protocol::Clang>) {
          send(c, fmt::format("(ok clang (ver {} {}))", x.min, x.max));
          c.clang_min = x.min;
          c.clang_max = x.max;
          // Every online coach learns which clang versions the player understands.
          for (auto& co : coaches_)
            if (co->connected)
              send_coach(*co, fmt::format("(clang (ver (p \"{}\" {}{}) {} {}))", c.team, c.id.unum,
                                          c.goalie ? " goalie" : "", x.min, x.max));
        } else if constexpr (std::is_same_v<T, protocol::SynchSee>) {
          s.synch_see = true;
          send(c, "(ok synch_see)");
        } else if constexpr (std::is_same_v<T, protocol::GaussianSee>) {
          s.gaussian = true;
          send(c, "(ok gaussian_see)");
        } else if constexpr (std::is_same_v<T, protocol::Compression>) {
          // No compression of replies here: level 0 is acknowledged, 1..9 refused, >9 ignored
          // silently as rcssserver (errors.txt E1.105).
          if (x.level == 0)
            send(c, "(ok compression 0)");
          else if (x.level >= 1 && x.level <= 9)
            send(c, "(warning compression_unsupported)");
        } else if constexpr (std::is_same_v<T, protocol::Bye>) {
          c.connected = false;
          registry_.leave(c.id);
          m.disable_player(c.id);
        } else if constexpr (std::is_same_v<T, protocol::PlayerInit> ||
                             std::is_same_v<T, protocol::Reconnect>) {
          ++stats_.bad_commands;
          send(c, "(error illegal_command_form)");
        }
      },
      cmd);
  close_discarded_clients();
}

void Server::close_discarded_clients() {
  // Player::discard disables the player, which closes its connection (RemoteClient::close); the
  // slot stays taken, and a red-carded player's reconnect is refused.
  for (auto& c : clients_)
    if (c->connected && match_->discipline(c->id).discarded) c->connected = false;
}

// ---------------------------------------------------------------- sensors

bool Server::in_breakdown() const {
  const Cycle t = match_->time();
  return std::any_of(breakdowns_.begin(), breakdowns_.end(),
                     [t](const Breakdown& b) { return t >= b.start && t < b.end; });
}

void Server::deliver_says(Client& c, std::string& buf) {
  const ServerParams& sp = options_.server;
  const PlayerState* me = match_->player(c.id);
  if (!me) return;
  c.hear_cap_our = std::min(sp.hear_max, c.hear_cap_our + sp.hear_inc);
  c.hear_cap_opp = std::min(sp.hear_max, c.hear_cap_opp + sp.hear_inc);
  const bool breakdown = in_breakdown();
  for (const Say& s : says_to_deliver_) {
    protocol::Hear h;
    h.time = match_->time();
    h.message = s.message;
    if (s.from == c.id) {
      h.from = protocol::Hear::From::Self;
    } else {
      if (me->pos.dist(s.pos) > sp.audio_cut_dist) continue;
      const bool our = s.from.side == c.id.side;
      if (our && (breakdown || !c.ear_our)) continue;
      if (!our && !c.ear_opp) continue;
      int& cap = our ? c.hear_cap_our : c.hear_cap_opp;
      const bool partial = our ? c.partial_our : c.partial_opp;
      h.from = our ? protocol::Hear::From::Teammate : protocol::Hear::From::Opponent;
      if (our) h.unum = s.from.unum;
      if (!partial && cap >= sp.hear_decay) {
        cap -= sp.hear_decay;
        // The direction from where the speaker is now, after the step (rcssserver flushes the
        // cached audio in the next cycle's sensors; golden/sensors: 49 of 49 hears fit the
        // speaker's new position, 40 its position when it spoke).
        const PlayerState* speaker = match_->player(s.from);
        h.dir = hear_direction(*me, speaker ? speaker->pos : s.pos);
      } else {
        h.message.reset();  // short form (hear T our U) / (hear T opp)
      }
    }
    buf = protocol::to_string(protocol::ServerMessage{h});
    send(c, buf);
  }
}

void Server::send_sensors(bool think) {
  Match& m = *match_;
  std::string buf;
  // The pointing arms (Arm::isPointing: for point_to_duration cycles after a pointto), seen by
  // the others in (see) and (fullstate).
  arms_.clear();
  for (const auto& cp : clients_)
    if (cp->sensor.point_target && cp->sensor.arm_expires > 0)
      arms_.push_back(PointingArm{cp->id, *cp->sensor.point_target});
  for (auto& cp : clients_) {
    Client& c = *cp;
    c.waited = false;
    if (!c.connected) continue;
    const PlayerState* p = m.player(c.id);
    if (!p) continue;
    c.waited = think;
    // A player's messages of the cycle are composed first and then sent back to back: the
    // client then wakes once for the burst instead of once per datagram (in a 22-client synch
    // match each datagram cost a context switch); what each client receives, and in which
    // order, is unchanged.
    c.hold = true;
    for (const RefereeEvent& e : heard_events_) {
      if (!e.heard) continue;
      send(c, fmt::format("(hear {} referee {})", e.time, e.message));
    }
    send(c, protocol::to_string(protocol::ServerMessage{make_sense_body(m, *p, c.sensor)}));
    const bool fullstate =
        c.id.side == Side::Left ? options_.server.fullstate_l : options_.server.fullstate_r;
    if (fullstate)
      send(c, protocol::to_string(protocol::ServerMessage{make_fullstate(m, *p, c.sensor, arms_)}));
    deliver_says(c, buf);
    for (const std::string& h : trainer_says_) send(c, fmt::format("(hear {} coach {})", m.time(), h));
    bool see = false;
    if (c.sensor.synch_see) {
      // Player::sendSynchVisual -> VisualSenderPlayer::sendVisual: a per-player counter of the
      // cycles since its last see (from its connection on, not reset by change_view) reaching the
      // view width's interval, so the phase is the player's own (golden/sensors).
      if (++c.see_count >= see_interval_steps(c.sensor.width)) {
        c.see_count = 0;
        see = true;
      }
    } else if (options_.server.synch_mode) {
      see = step_count_ % static_cast<std::uint64_t>(see_interval_steps(c.sensor.width)) == 0;
    } else {
      // Asynchronous see: narrow 75 / normal 150 / wide 300 ms, halved for low quality; one
      // see at most per cycle here (rcssserver may send two inside one 100 ms cycle).
      double interval = c.sensor.width == ViewWidth::Narrow   ? 75.0
                        : c.sensor.width == ViewWidth::Normal ? 150.0
                                                              : 300.0;
      if (c.sensor.quality == ViewQuality::Low) interval /= 2.0;
      c.see_acc_ms += options_.server.simulator_step;
      if (c.see_acc_ms >= interval) {
        c.see_acc_ms -= interval;
        see = true;
      }
    }
    if (see)
      send(c, protocol::to_string(protocol::ServerMessage{make_see(m, *p, c.sensor, sensor_rng_, arms_)}));
    if (think) send(c, "(think)");
    flush(c);
  }
  trainer_says_.clear();
  deliver_coach_messages(buf);
  send_global_views(think);
  says_to_deliver_.clear();
  heard_events_.clear();
}

// ---------------------------------------------------------------- faults and the step

void Server::update_faults() {
  const MiniParams& mp = options_.mini;
  const Cycle t = match_->time();
  const double cycles_per_s = 1000.0 / options_.server.simulator_step;
  if (mp.comm_breakdown_every > 0.0 && t >= next_breakdown_ && t > 0 && !match_->finished()) {
    const double dur_s = fault_rng_.uniform(0.0, std::max(0.0, mp.comm_breakdown_max));
    const Breakdown b{t, t + static_cast<Cycle>(std::lround(dur_s * cycles_per_s))};
    breakdowns_.push_back(b);
    next_breakdown_ = t + static_cast<Cycle>(std::lround(mp.comm_breakdown_every * cycles_per_s));
    if (rcg_)
      (void)rcg_->write_msg(protocol::MsgRecord{t, 1, fmt::format("(comm_breakdown {} {})", b.start, b.end)});
  }
}

void Server::publish_events(bool immediate) {
  Match& m = *match_;
  if (m.recoveries() != recoveries_seen_) {
    // Player::recoverAll (the kick-off of a normal half) also refills the hear capacity.
    recoveries_seen_ = m.recoveries();
    for (auto& c : clients_) c->hear_cap_our = c->hear_cap_opp = options_.server.hear_max;
  }
  for (RefereeEvent& e : m.take_events()) {
    // The text log has what the players hear: rcssserver writes goal_l_N, not the goal_l mode.
    if (rcl_ && e.heard) {
      logio::RclRecord r;
      r.time = e.time;
      r.stime = e.stoppage;
      r.kind = logio::RclKind::Referee;
      r.message = e.message;
      (void)rcl_->write(r);
    }
    if (e.mode) {
      pending_modes_.push_back(*e.mode);
      if (*e.mode == PlayMode::PlayOn) last_playon_start_ = e.time;
    }
    if (e.heard) {
      // The trainer hears the referee as (hear referee T msg) with its ear on; online coaches
      // as (hear T referee msg), both at once.
      if (trainer_ && trainer_->ear && trainer_->peer.port != 0)
        send_trainer(fmt::format("(hear referee {} {})", e.time, e.message));
      for (auto& co : coaches_)
        if (co->connected) send_coach(*co, fmt::format("(hear {} referee {})", e.time, e.message));
    }
    if (immediate) {
      // A trainer's or monitor's change is heard by the players at once (between their
      // (think) and the next sense_body), not with the next sensors.
      if (e.heard)
        for (auto& c : clients_)
          if (c->connected) send(*c, fmt::format("(hear {} referee {})", e.time, e.message));
    } else {
      heard_events_.push_back(std::move(e));
    }
  }
  // The referee's kick-off (Stadium::kickOff from the auto kick-off) assigns the player types;
  // a trainer's (change_mode kick_off_l) does not (only kickOff() does it).
  if (!immediate) assign_types_at_kick_off();
}

void Server::assign_types_at_kick_off() {
  // Stadium::kickOff at time 0 runs Team::assignPlayerTypes once.
  const PlayMode md = match_->mode();
  if (types_assigned_ || match_->time() != 0 || (md != PlayMode::KickOffLeft && md != PlayMode::KickOffRight))
    return;
  types_assigned_ = true;
  for (Side side : {Side::Left, Side::Right}) {
    std::optional<Unum> goalie;
    for (const auto& c : clients_)
      if (c->id.side == side && c->goalie) goalie = c->id.unum;
    for (const auto& [unum, type] :
         books_[side == Side::Left ? 0 : 1].assign_default_types(options_.player, options_.server, goalie)) {
      PlayerState* p = match_->player(PlayerId{side, unum});
      if (!p) continue;
      // The book already counted it; change the player and tell everyone.
      const TypeBook saved = books_[side == Side::Left ? 0 : 1];
      substitute(PlayerId{side, unum}, type);
      books_[side == Side::Left ? 0 : 1] = saved;
    }
  }
}

void Server::substitute(PlayerId id, int type) {
  PlayerState* p = match_->player(id);
  if (!p || type < 0 || type >= static_cast<int>(types_.size())) return;
  books_[id.side == Side::Left ? 0 : 1].substitute(id.unum, type, match_->time());
  // Player::substitute: the new type, recoverAll (stamina, effort, recovery, capacity) and the
  // cards cleared.
  const PlayerType& t = types_[static_cast<std::size_t>(type)];
  p->type_id = t.id;
  p->stamina = options_.server.stamina_max;
  p->recovery = 1.0;
  p->effort = t.effort_max;
  p->capacity = options_.server.stamina_capacity;
  match_->clear_cards(id);
  for (auto& c : clients_) {
    if (c->id == id) c->hear_cap_our = c->hear_cap_opp = options_.server.hear_max;
    if (!c->connected || c->sensor.version < 7) continue;
    if (c->id.side == id.side)
      send(*c, fmt::format("(change_player_type {} {})", id.unum, type));
    else
      send(*c, fmt::format("(change_player_type {})", id.unum));
  }
  for (auto& co : coaches_) {
    if (!co->connected || co->version < 7.0) continue;
    if (co->side == id.side)
      send_coach(*co, fmt::format("(change_player_type {} {})", id.unum, type));
    else
      send_coach(*co, fmt::format("(change_player_type {})", id.unum));
  }
}

void Server::step() {
  Match& m = *match_;
  const Cycle before = m.time();
  const PlayMode mode_before = m.mode();
  m.step();
  ++stats_.steps;
  ++step_count_;
  for (auto& c : clients_) {
    SensorState& s = c->sensor;
    if (s.arm_movable > 0) --s.arm_movable;
    if (s.arm_expires > 0 && --s.arm_expires == 0) s.point_target.reset();
  }
  // Says of this cycle are heard with the next sensors (mini::comm_drop loses each with P).
  for (Say& s : says_) {
    if (options_.mini.comm_drop > 0.0 && fault_rng_.bernoulli(options_.mini.comm_drop)) {
      ++stats_.says_dropped;
      continue;
    }
    says_to_deliver_.push_back(std::move(s));
  }
  says_.clear();
  publish_events(false);
  if (m.time() != before) update_faults();
  if (!kicked_off_ && m.mode() != PlayMode::BeforeKickOff) {
    // The match proper starts here: restart every generator and the see schedule from the
    // seed, so that how long the clients took to connect (steps before the kick-off, which
    // draw noise for their turns) does not change the match. Same seed + same commands after
    // the kick-off => same rcg.
    kicked_off_ = true;
    match_rng_ = SeededRng(seed_);
    sensor_rng_ = SeededRng(seed_ ^ 0x5e5503u);
    fault_rng_ = SeededRng(seed_ ^ 0xfa017u);
    step_count_ = 0;
  }
  // rcssserver writes no show for a step that starts or ends before the kick-off: the log
  // starts at "(show 1", has no show 3000 (half time) and resumes at "(playmode 3001 kick_off_r)".
  if (mode_before != PlayMode::BeforeKickOff && m.mode() != PlayMode::BeforeKickOff) write_show();
  send_monitor_shows();
}

bool Server::all_done() const {
  // Only the players sent (think) this cycle are waited for (Stadium::doSendThink takes its list
  // of players to wait for before sending): one that connects during the wait gets its first
  // (think) next cycle and would otherwise stall this one for synch_timeout_ms.
  if (!std::all_of(clients_.begin(), clients_.end(),
                   [](const auto& c) { return !c->connected || !c->waited || c->done; }))
    return false;
  // The trainer and the online coaches are waited for while their eye is on (they get (think)).
  if (trainer_ && trainer_->eye && trainer_->peer.port != 0 && !trainer_->done) return false;
  return std::all_of(coaches_.begin(), coaches_.end(),
                     [](const auto& co) { return !co->connected || !co->eye || co->done; });
}

void Server::run_synch_cycle() {
  const auto start = clock_.now();
  send_sensors(true);
  finish_synch_cycle(start);
}

void Server::finish_synch_cycle() { finish_synch_cycle(clock_.now()); }

void Server::finish_synch_cycle(Clock::TimePoint start) {
  const auto deadline = start + std::chrono::milliseconds(options_.mini.synch_timeout_ms);
  bool timed_out = false;
  // Wait first, then read what the wait found readable: right after the sensors went out few
  // (done)s are in, and a poll() without the wait's hint tries every socket (~27 failing reads).
  // Nobody to wait for: one read, so that connections and commands are still taken in.
  bool polled = false;
  for (;;) {
    if (all_done()) {
      if (polled) break;
      poll();
      polled = true;
      continue;
    }
    if (clock_.now() >= deadline) {
      timed_out = true;
      break;
    }
    wait_for_datagrams(deadline);
    poll();
    polled = true;
  }
  if (timed_out) ++stats_.synch_timeouts;
  for (auto& c : clients_) {
    if (!c->connected) continue;
    if (c->done) {
      c->misses = 0;
    } else if (c->waited && ++c->misses >= options_.mini.synch_max_misses) {
      // Given up: the player stays on the field but no longer stalls the cycle.
      c->connected = false;
      ++stats_.clients_gone;
    }
    c->done = false;
  }
  // A trainer or coach that stays silent is given up the same way (no longer waited for).
  auto account = [&](bool waited, bool& done, int& misses) {
    if (waited) {
      if (done)
        misses = 0;
      else
        ++misses;
    }
    done = false;
    return misses >= options_.mini.synch_max_misses;
  };
  if (trainer_ && account(trainer_->eye, trainer_->done, trainer_->misses)) {
    trainer_->eye = false;
    ++stats_.clients_gone;
  }
  for (auto& co : coaches_)
    if (co->connected && account(co->eye, co->done, co->misses)) {
      co->eye = false;
      ++stats_.clients_gone;
    }
  execute_queued();
  // Stadium::doSendThink sleeps 50 ms per cycle only while time() <= 0 (players still
  // connecting), not in the before_kick_off of the second half.
  if (match_->mode() == PlayMode::BeforeKickOff && match_->time() <= 0) {
    const auto min_end = start + std::chrono::milliseconds(options_.mini.before_kick_off_step_ms);
    while (clock_.now() < min_end) {
      poll();
      wait_for_datagrams(min_end);
    }
  }
  step();
}

void Server::run_realtime_cycle() {
  const auto start = clock_.now();
  send_sensors(false);
  const auto end = start + std::chrono::milliseconds(options_.server.simulator_step);
  while (clock_.now() < end) {
    poll();
    wait_for_datagrams(end);
  }
  step();
}

Expected<std::string> Server::run(const std::function<bool()>& should_stop) {
  while (!match_->finished() && !should_stop()) {
    if (options_.server.synch_mode)
      run_synch_cycle();
    else
      run_realtime_cycle();
  }
  // Let clients see time_over before the logs close (sense_body + referee hear).
  send_sensors(options_.server.synch_mode);
  return close_logs();
}

}  // namespace unison::server
