#include "player_sessions.hpp"

#include <algorithm>
#include <cmath>
#include <span>

#include "protocol_versions.hpp"
#include "unison/server/net/admission.hpp"
#include "unison/sim/physics.hpp"

namespace unison::server {

void PlayerSession::send(std::string_view text) {
  if (!connected) return;
  if (hold) {
    // Composed now, sent by flush(): the message buffers are reused from cycle to cycle and
    // already carry rcssserver's trailing NUL.
    if (outbox_n == outbox.size()) outbox.emplace_back();
    std::string& b = outbox[outbox_n++];
    b.assign(text);
    b.push_back('\0');
    return;
  }
  send_message(*socket, peer, text);
}

void PlayerSession::flush() {
  hold = false;
  // One burst (UDP: one sendmmsg): the client finds all of its messages queued when it wakes;
  // sent one by one, the woken client often preempted the server after the first sendto, read
  // that datagram alone, slept again and was woken once more per datagram.
  if (connected && outbox_n > 0)
    (void)socket->send_burst(peer, std::span<const std::string>(outbox.data(), outbox_n));
  outbox_n = 0;  // UDP: failures are counted by the transport, never fatal
}

PlayerSessions::PlayerSessions(const Options& options, Match& match, const std::vector<PlayerType>& types)
    : options_(options), match_(match), types_(types) {}

PlayerSession& PlayerSessions::add(std::unique_ptr<PlayerSession> session) {
  PlayerSession& ref = *session;
  sessions_.push_back(std::move(session));
  std::sort(sessions_.begin(), sessions_.end(), [](const auto& a, const auto& b) {
    if (a->id.side != b->id.side) return a->id.side == Side::Left;
    return a->id.unum < b->id.unum;
  });
  return ref;
}

PlayerSession* PlayerSessions::at_endpoint(const net::Endpoint& e) {
  for (auto& s : sessions_)
    if (s->peer == e && s->connected) return s.get();
  return nullptr;
}

const PlayerSession* PlayerSessions::find(PlayerId id) const {
  const PlayerSession* found = nullptr;
  for (const auto& s : sessions_)
    if (s->id == id) found = s.get();
  return found;
}

int PlayerSessions::connected() const {
  return static_cast<int>(
      std::count_if(sessions_.begin(), sessions_.end(), [](const auto& s) { return s->connected; }));
}

const SensorState* PlayerSessions::sensor_state(PlayerId id) const {
  for (const auto& s : sessions_)
    if (s->id == id && s->connected) return &s->sensor;
  return nullptr;
}

void PlayerSessions::send_init_params(PlayerSession& s) {
  send_parameters(options_, types_, params_version(s.sensor.version), [&](std::string_view m) { s.send(m); });
}

void PlayerSessions::leave(PlayerSession& s) {
  s.connected = false;
  registry_.leave(s.id);
  match_.disable_player(s.id);
}

void PlayerSessions::close_discarded() {
  for (auto& s : sessions_)
    if (s->connected && match_.discipline(s->id).discarded) s->connected = false;
}

void PlayerSessions::advance_arms() {
  for (auto& s : sessions_) {
    SensorState& ss = s->sensor;
    if (ss.arm_movable > 0) --ss.arm_movable;
    if (ss.arm_expires > 0 && --ss.arm_expires == 0) ss.point_target.reset();
  }
}

std::optional<double> PlayerSessions::pointing_dir(PlayerId id) const {
  for (const auto& s : sessions_) {
    if (s->id != id || !s->sensor.point_target || s->sensor.arm_expires <= 0) continue;
    const PlayerState* p = match_.player(id);
    if (!p) return std::nullopt;
    const Vec2 d = *s->sensor.point_target - p->pos;
    return std::round(std::atan2(d.y, d.x) * 180.0 / sim::kPi);
  }
  return std::nullopt;
}

}  // namespace unison::server
