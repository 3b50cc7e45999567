#include "monitor_port.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "../coach/coach_commands.hpp"
#include "../coach/scan.hpp"
#include "../coach/trainer_port.hpp"
#include "../game_log.hpp"
#include "../player_sessions.hpp"
#include "../protocol_versions.hpp"
#include "unison/model/pitch.hpp"
#include "unison/protocol/monitor.hpp"
#include "unison/protocol/sexpr.hpp"
#include "unison/server/match_control.hpp"
#include "unison/server/net/admission.hpp"

namespace unison::server {

using detail::Scan;

namespace {
/// dispinfo coordinates are scaled by rcssserver's SHOWINFO_SCALE.
constexpr double kShowInfoScale = 16.0;
/// The show formats core/protocol writes (a monitor asking for another gets the nearest).
constexpr int kMinShowVersion = 3, kMaxShowVersion = 5;
/// A uniform number read from a monitor command is clamped to this before the Match looks it up.
constexpr long kMaxUnumRead = 99;
/// [characters] %7[^)]: the longest card word read.
constexpr std::size_t kCardScanMax = 7;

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

MonitorPort::MonitorPort(const Options& options, Match& match, const std::vector<PlayerType>& types,
                         PlayerSessions& sessions, TrainerPort& trainer, MatchControl& control,
                         ServerStats& stats)
    : options_(options),
      match_(match),
      types_(types),
      sessions_(sessions),
      trainer_(trainer),
      control_(control),
      stats_(stats) {}

void MonitorPort::send(Monitor& mon, std::string_view text) {
  if (mon.peer && mon.peer->port != 0) send_message(*mon.socket, *mon.peer, text);
}

void MonitorPort::add(int version, const net::Endpoint& peer, std::unique_ptr<net::Transport> socket) {
  auto mon = std::make_unique<Monitor>();
  mon->version = version;
  mon->peer = peer;
  mon->socket = std::move(socket);
  // The parameters at once (rcssserver parseMonitorInit sends no init reply).
  send_parameters(options_, types_, kParamsForMonitor,
                  [&](std::string_view m) { send_message(*mon->socket, peer, m); });
  monitors_.push_back(std::move(mon));
}

void MonitorPort::send_shows() {
  if (monitors_.empty()) return;
  protocol::ShowRecord show = build_show(match_, sessions_);
  show.playmode = match_.mode();
  show.teams = team_scores(match_);
  for (auto& mon : monitors_) {
    const int v = std::clamp(mon->version, kMinShowVersion, kMaxShowVersion);
    send(*mon, protocol::serialize_show(show, protocol::ShowFormat{v, true}));
  }
}

void MonitorPort::send_msg(Monitor& mon, std::string_view text) {
  send(mon, protocol::serialize_msg(protocol::MsgRecord{match_.time(), 1, std::string(text)}));
}

void MonitorPort::handle(Monitor& mon, const net::Datagram& d) {
  if (!mon.peer || mon.peer->port == 0) return;
  const auto admitted = admit_datagram(d, static_cast<std::size_t>(options_.mini.max_datagram), stats_);
  if (!admitted) return;
  command(mon, admitted->text);
}

void MonitorPort::command(Monitor& mon, std::string_view text) {
  Match& m = match_;
  auto bad = [&] {
    ++stats_.bad_commands;
    send_msg(mon, "(error illegal_command_form)");
  };
  // Monitor::parseCommand compares (dispbye) and (dispstart) exactly, the rest by prefix.
  if (text == "(dispbye)") {
    mon.peer.reset();
    return;
  }
  if (text == "(dispstart)") {
    // Stadium::kickOff from the monitor's "kick off" button.
    if (m.mode() == PlayMode::BeforeKickOff) {
      m.start_half_kick_off(m.kick_off_side());
      control_.publish_events(true);
      control_.assign_types_at_kick_off();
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
    m.discard_player(PlayerId{*side, static_cast<Unum>(std::clamp<long>((*v)[1], 0, kMaxUnumRead))});
    sessions_.close_discarded();
    return;
  }
  if (text.starts_with("(compression")) {
    auto v = scan_ints("compression", 1);
    if (!v || (*v)[0] > kMaxCompressionLevel) return bad();
    send_msg(mon, compression_reply((*v)[0]));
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
    control_.publish_events(true);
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
        card = s.set([](char c) { return c != ')'; }, kCardScanMax);
      }
    }
    if (!card || (*card != "yellow" && *card != "red")) return bad();
    const auto card_side = monitor_side(*side);
    if (!card_side || *card_side == Side::Neutral) return;
    // Stadium::yellowCard / redCard: the referee's message, and a red card (or a second yellow)
    // sends the player off.
    const PlayerId who{*card_side, static_cast<Unum>(std::clamp<long>(*unum, 0, kMaxUnumRead))};
    if (*card == "yellow")
      m.yellow_card(who);
    else
      m.red_card(who);
    sessions_.close_discarded();
    control_.publish_events(true);
    return;
  }
  if (options_.server.coach || options_.server.coach_w_referee) {
    // The trainer's commands from a monitor, answered on the message board.
    const auto name = detail::command_name(text);
    if (name && (*name == "start" || *name == "change_mode" || *name == "move" || *name == "recover" ||
                 *name == "check_ball")) {
      for (const std::string& r : trainer_.command_for_monitor(text)) {
        std::string_view rv = r;
        while (!rv.empty() && rv.back() == '\n') rv.remove_suffix(1);
        if (rv.starts_with("(hear")) continue;  // referee messages reach everyone else already
        send_msg(mon, rv);
      }
      return;
    }
  }
  bad();
}

}  // namespace unison::server
