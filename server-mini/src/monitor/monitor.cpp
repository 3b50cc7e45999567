// Monitors (rcssserver monitor.cpp, dispsender.cpp): after (dispinit [version N]) on the player
// port a monitor gets the parameters and then one (show ...) per step from a port of its own
// (versions 3-5 as core/protocol writes them), and may send rcssserver's monitor commands:
// (dispstart), (dispbye), (dispfoul X Y SIDE), (dispplayer SIDE UNUM X Y ANG),
// (dispdiscard SIDE UNUM), (dispcard SIDE UNUM yellow|red), (compression N), and in coach mode
// the trainer's start/change_mode/move/recover/check_ball. Replies come as (msg T 1 "...").
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "../coach/scan.hpp"
#include "../server_internal.hpp"
#include "unison/model/pitch.hpp"
#include "unison/protocol/monitor.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/coach_view.hpp"

namespace unison::server {

using detail::Scan;

namespace {
/// dispinfo coordinates are scaled by rcssserver's SHOWINFO_SCALE.
constexpr double kShowInfoScale = 16.0;

/// rcssserver's side numbers in monitor commands: LEFT 1, NEUTRAL 0, RIGHT -1.
std::optional<Side> monitor_side(long v) {
  if (v == 1) return Side::Left;
  if (v == -1) return Side::Right;
  if (v == 0) return Side::Neutral;
  return std::nullopt;
}

/// Referee::truncateToPitch: inside the lines.
Vec2 truncate_to_pitch(Vec2 p) {
  return Vec2{std::clamp(p.x, -Pitch::kHalfLength, Pitch::kHalfLength),
              std::clamp(p.y, -Pitch::kHalfWidth, Pitch::kHalfWidth)};
}
}  // namespace

void Server::send_monitor_shows() {
  if (monitors_.empty()) return;
  protocol::ShowRecord show = build_show();
  show.playmode = match_->mode();
  show.teams = team_scores();
  for (auto& mon : monitors_) {
    if (mon->peer.port == 0) continue;
    const int v = std::clamp(mon->version, 3, 5);
    send(*mon->socket, mon->peer, protocol::serialize_show(show, protocol::ShowFormat{v, true}));
  }
}

void Server::send_monitor_msg(Monitor& mon, std::string_view text) {
  if (mon.peer.port == 0) return;
  send(*mon.socket, mon.peer,
       protocol::serialize_msg(protocol::MsgRecord{match_->time(), 1, std::string(text)}));
}

void Server::handle_monitor(Monitor& mon, const net::Datagram& d) {
  ++stats_.datagrams;
  if (mon.peer.port == 0) return;
  if (d.data.size() > static_cast<std::size_t>(options_.mini.max_datagram)) {
    ++stats_.dropped_oversized;
    return;
  }
  const std::string_view text = protocol::truncate_at_nul(d.data);
  if (detail::is_binary(text)) {
    ++stats_.dropped_binary;
    return;
  }
  monitor_command(mon, text);
}

void Server::monitor_command(Monitor& mon, std::string_view text) {
  Match& m = *match_;
  auto bad = [&] {
    ++stats_.bad_commands;
    send_monitor_msg(mon, "(error illegal_command_form)");
  };
  // Monitor::parseCommand compares (dispbye) and (dispstart) exactly, the rest by prefix.
  if (text == "(dispbye)") {
    mon.peer = net::Endpoint{"", 0};
    return;
  }
  if (text == "(dispstart)") {
    // Stadium::kickOff from the monitor's "kick off" button.
    if (m.mode() == PlayMode::BeforeKickOff) {
      m.start_half_kick_off(m.kick_off_side());
      publish_events(true);
      assign_types_at_kick_off();
    }
    return;
  }
  auto scan_ints = [&](std::string_view head, int count) -> std::optional<std::vector<long>> {
    Scan s(text);
    if (!s.lit('(') || !s.word(head)) return std::nullopt;
    std::vector<long> v;
    for (int i = 0; i < count; ++i) {
      auto x = s.integer();
      if (!x) return std::nullopt;
      v.push_back(*x);
    }
    if (!s.lit(')')) return std::nullopt;
    return v;
  };
  if (text.starts_with("(dispplayer")) {
    auto v = scan_ints("dispplayer", 5);
    if (!v) return bad();
    const auto side = monitor_side((*v)[0]);
    if (!side || *side == Side::Neutral || (*v)[1] < 1 || (*v)[1] > kMaxPlayers) return;
    if (PlayerState* p = m.player(PlayerId{*side, static_cast<Unum>((*v)[1])})) {
      // Stadium::movePlayer with the given angle and zero velocity.
      p->pos =
          Vec2{static_cast<double>((*v)[2]) / kShowInfoScale, static_cast<double>((*v)[3]) / kShowInfoScale};
      p->body = Angle::deg(static_cast<double>((*v)[4]));
      p->vel = Vec2{};
      m.resolve_collisions();
    }
    return;
  }
  if (text.starts_with("(dispdiscard")) {
    auto v = scan_ints("dispdiscard", 2);
    if (!v) return bad();
    const auto side = monitor_side((*v)[0]);
    if (!side || *side == Side::Neutral) return;
    // Stadium::discardPlayer -> Player::discard: the player leaves the field and its client is
    // closed.
    m.discard_player(PlayerId{*side, static_cast<Unum>(std::clamp<long>((*v)[1], 0, 99))});
    close_discarded_clients();
    return;
  }
  if (text.starts_with("(compression")) {
    auto v = scan_ints("compression", 1);
    if (!v || (*v)[0] > 9) return bad();
    if ((*v)[0] <= 0)
      send_monitor_msg(mon, fmt::format("(ok compression {})", (*v)[0]));
    else
      send_monitor_msg(mon, "(warning compression_unsupported)");
    return;
  }
  if (text.starts_with("(dispfoul")) {
    auto v = scan_ints("dispfoul", 3);
    if (!v) return bad();
    const auto side = monitor_side((*v)[2]);
    if (!side) return;
    const Vec2 pos = truncate_to_pitch(
        Vec2{static_cast<double>((*v)[0]) / kShowInfoScale, static_cast<double>((*v)[1]) / kShowInfoScale});
    if (*side == Side::Neutral) {
      // Stadium::dropBall: drop_ball at the spot, then play_on.
      m.place_ball(pos);
      m.change_mode(PlayMode::DropBall);
      m.change_mode(PlayMode::PlayOn);
    } else {
      // Stadium::callFoul: "foul_<fouling side>" and a free kick for `side` at the spot.
      m.announce(*side == Side::Left ? "foul_r" : "foul_l");
      m.place_ball(pos);
      m.change_mode(*side == Side::Left ? PlayMode::FreeKickLeft : PlayMode::FreeKickRight);
    }
    publish_events(true);
    return;
  }
  if (text.starts_with("(dispcard")) {
    Scan s(text);
    std::optional<long> side, unum;
    std::optional<std::string_view> card;
    if (s.lit('(') && s.word("dispcard")) {
      side = s.integer();
      if (side) unum = s.integer();
      if (unum) {
        s.ws();
        card = s.set([](char c) { return c != ')'; }, 7);
      }
    }
    if (!card || (*card != "yellow" && *card != "red")) return bad();
    const auto card_side = monitor_side(*side);
    if (!card_side || *card_side == Side::Neutral) return;
    // Stadium::yellowCard / redCard: the referee's message, and a red card (or a second yellow)
    // sends the player off.
    const PlayerId who{*card_side, static_cast<Unum>(std::clamp<long>(*unum, 0, 99))};
    if (*card == "yellow")
      m.yellow_card(who);
    else
      m.red_card(who);
    close_discarded_clients();
    publish_events(true);
    return;
  }
  if (options_.server.coach || options_.server.coach_w_referee) {
    // The trainer's commands from a monitor, answered on the message board. A trainer-less
    // monitor reuses the trainer code with its replies redirected.
    const auto name = detail::command_name(text);
    if (name && (*name == "start" || *name == "change_mode" || *name == "move" || *name == "recover" ||
                 *name == "check_ball")) {
      std::unique_ptr<Trainer> saved = std::move(trainer_);
      auto capture = std::make_unique<Trainer>();
      trainer_ = std::move(capture);
      trainer_->version = 18.0;
      // The replies go to a memory buffer: collect them via a local socket-less trainer.
      std::vector<std::string> replies;
      {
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
        trainer_->socket = std::make_unique<Collect>(&replies);
        trainer_->peer = net::Endpoint{"monitor", 1};
        trainer_command(text);
      }
      trainer_ = std::move(saved);
      for (const std::string& r : replies) {
        std::string_view rv = r;
        while (!rv.empty() && rv.back() == '\n') rv.remove_suffix(1);
        if (rv.starts_with("(hear")) continue;  // referee messages reach everyone else already
        send_monitor_msg(mon, rv);
      }
      return;
    }
  }
  bad();
}

}  // namespace unison::server
