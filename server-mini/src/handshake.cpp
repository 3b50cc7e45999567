#include "handshake.hpp"

#include <fmt/core.h>

#include "game_log.hpp"
#include "monitor/monitor_port.hpp"
#include "player_sessions.hpp"
#include "protocol_versions.hpp"
#include "unison/protocol/monitor.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/server/net/admission.hpp"

namespace unison::server {

Handshake::Handshake(const Options& options, Match& match, PlayerSessions& sessions, MonitorPort& monitors,
                     std::array<TypeBook, 2>& books, GameLog& log, std::unique_ptr<net::Transport> init_port,
                     const SocketFactory& new_socket, ServerStats& stats)
    : options_(options),
      match_(match),
      sessions_(sessions),
      monitors_(monitors),
      books_(books),
      log_(log),
      init_port_(std::move(init_port)),
      new_socket_(new_socket),
      stats_(stats) {}

void Handshake::error(const net::Datagram& d, std::string_view token) {
  send_message(*init_port_, d.from,
               protocol::to_string(protocol::ServerMessage{protocol::ErrorMsg{std::string(token)}}));
}

void Handshake::handle(const net::Datagram& d) {
  const auto admitted = admit_datagram(d, static_cast<std::size_t>(options_.mini.max_datagram), stats_);
  if (!admitted) return;
  const std::string_view text = admitted->text;
  // A connected client writing to the init port is answered from its own port (rcssserver).
  if (PlayerSession* c = sessions_.at_endpoint(d.from)) {
    c->send("(error only_init_allowed_on_init_port)");
    return;
  }
  if (text.starts_with("(dispinit")) {
    // A monitor (rcssserver parseMonitorInit): no init reply; the parameters, then a show every
    // step from a port of its own.
    auto v = protocol::parse_dispinit(text);
    if (!v) {
      error(d, "unknown_command");  // errors.txt E1.014: (dispinit version abc)
      return;
    }
    auto sock = new_socket_();
    if (!sock) return;
    monitors_.add(*v, d.from, std::move(*sock));
    return;
  }
  if (auto rc = parse_reconnect(text)) {
    reconnect(d, text, *rc);
    return;
  }
  init(d, text);
}

void Handshake::reconnect(const net::Datagram& d, std::string_view text, const ReconnectRequest& rc) {
  if (!rc.unum) error(d, "illegal_command_form");
  auto id = sessions_.registry().reconnect(rc, match_.mode());
  if (!id) {
    error(d, id.error().message);
    return;
  }
  if (match_.has_red_card(*id)) {
    error(d, "red_carded_player");  // Stadium::reconnectPlayer
    return;
  }
  for (std::size_t i = 0; i < sessions_.size(); ++i) {
    PlayerSession& c = sessions_[i];
    if (c.id != *id) continue;
    auto sock = new_socket_();
    if (!sock) {
      error(d, "socket_open_failed");
      return;
    }
    c.socket = std::move(*sock);
    c.peer = d.from;
    c.connected = true;
    c.misses = 0;
    if (PlayerState* p = match_.player(*id)) p->enabled = true;
    c.send(fmt::format("(reconnect {} {})", side_char(id->side), to_string(match_.mode())));
    sessions_.send_init_params(c);
    log_.player_said(c, text);
    return;
  }
  error(d, "no_such_team_or_player");
}

void Handshake::init(const net::Datagram& d, std::string_view text) {
  auto req = parse_player_init(text);
  if (!req) {
    error(d, req.error().message);
    return;
  }
  auto joined = sessions_.registry().join(*req);
  if (!joined) {
    error(d, joined.error().message);
    return;
  }
  auto sock = new_socket_();
  if (!sock) {
    error(d, "connection_failed");
    return;
  }
  auto c = std::make_unique<PlayerSession>();
  c->id = joined->id;
  c->goalie = joined->goalie;
  c->team = req->team;
  c->socket = std::move(*sock);
  c->peer = d.from;
  c->sensor.version = static_cast<int>(req->version);
  c->hear_cap_our = c->hear_cap_opp = options_.server.hear_max;
  TeamState& ts = match_.team(c->id.side);
  if (ts.name.empty()) ts.name = req->team;
  PlayerState& p = match_.add_player(c->id, c->goalie);
  // rcssserver: left players face the opponent goal (body 0 in the global frame), right players
  // start with body 0 too (facing their own goal; SPEC §0.1).
  p.body = Angle{};
  PlayerSession& ref = sessions_.add(std::move(c));
  ref.send(fmt::format("(init {} {} {})", side_char(ref.id.side), ref.id.unum, to_string(match_.mode())));
  sessions_.send_init_params(ref);
  TypeBook& book = books_[ref.id.side == Side::Left ? 0 : 1];
  book.add_player(ref.id.unum);
  // InitSenderPlayer::sendChangedPlayers: the substitutions made so far (teammates with type).
  if (ref.sensor.version >= kVersionChangePlayerType) {
    for (const PlayerState& q : match_.players()) {
      if (q.id == ref.id || !books_[q.id.side == Side::Left ? 0 : 1].substituted(q.id.unum)) continue;
      ref.send(change_player_type_message(q.id, q.type_id, ref.id.side));
    }
  }
  if (ref.sensor.version >= kVersionSynchSee) {
    ref.sensor.synch_see = true;  // Player::initObservationMode: v18+ are always synch_see
    ref.send("(ok synch_see)");
  }
  log_.player_said(ref, text);
}

}  // namespace unison::server
