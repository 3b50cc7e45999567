#include "command_executor.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <vector>

#include "coach/online_coach_port.hpp"
#include "coach/scan.hpp"
#include "coach/trainer_port.hpp"
#include "game_log.hpp"
#include "hearing.hpp"
#include "player_sessions.hpp"
#include "protocol_versions.hpp"
#include "unison/protocol/server_messages.hpp"
#include "unison/server/net/admission.hpp"

namespace unison::server {

namespace {

/// [m] Player::changeFocus bounds the focus distance to [0, 40] (rcssserver 18+).
constexpr double kMaxFocusDist = 40.0;

/// The top-level (...) groups of a datagram, so that the commands before a bad one still run
/// (rcssserver executes each command as it parses it). False when text outside parentheses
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

}  // namespace

CommandExecutor::CommandExecutor(const Options& options, Match& match, PlayerSessions& sessions,
                                 Hearing& hearing, TrainerPort& trainer, OnlineCoachPort& coaches,
                                 GameLog& log, ServerStats& stats)
    : options_(options),
      match_(match),
      sessions_(sessions),
      hearing_(hearing),
      trainer_(trainer),
      coaches_(coaches),
      log_(log),
      stats_(stats) {}

void CommandExecutor::illegal(PlayerSession& c) {
  ++stats_.bad_commands;
  c.send("(error illegal_command_form)");
}

void CommandExecutor::handle(PlayerSession& c, const net::Datagram& d) {
  if (!c.connected) return;  // after (bye): ignored, as rcssserver
  const auto admitted = admit_datagram(d, static_cast<std::size_t>(options_.mini.max_datagram), stats_);
  if (!admitted) return;
  const std::string_view text = admitted->text;
  c.misses = 0;
  if (!admitted->nul_terminated && c.sensor.version >= kVersionNulWarning)
    c.send("(warning message_not_null_terminated)");
  log_.player_said(c, text);
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    illegal(c);  // empty (e.g. a NUL first): rcssserver's parser fails on it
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
      illegal(c);
      return;
    }
    for (const auto& cmd : *one) dispatch(c, cmd);
  }
  if (!readable || groups.empty()) illegal(c);
}

void CommandExecutor::dispatch(PlayerSession& c, const protocol::PlayerCommand& cmd) {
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

void CommandExecutor::execute_queued() {
  for (std::size_t i = 0; i < sessions_.size(); ++i) {
    PlayerSession& c = sessions_[i];
    std::vector<protocol::PlayerCommand> cmds;
    cmds.swap(c.queued);
    for (const auto& cmd : cmds) execute(c, cmd);
  }
}

void CommandExecutor::execute(PlayerSession& c, const protocol::PlayerCommand& cmd) {
  Match& m = match_;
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
              if (out.move->too_many_moves) c.send("(error too_many_moves)");
              if (out.move->to_opponent_field) c.send("(warning moving_to_opponent_field)");
              if (out.move->moved && m.mode() == PlayMode::BeforeKickOff) m.resolve_collisions();
            }
          }
        } else if constexpr (std::is_same_v<T, TurnNeck>) {
          m.apply_command(c.id, x);
        } else if constexpr (std::is_same_v<T, protocol::Say>) {
          if (!std::all_of(x.message.begin(), x.message.end(), detail::say_char)) {
            illegal(c);
            return;
          }
          if (static_cast<int>(x.message.size()) > sp.say_msg_size) return;  // silently dropped
          ++s.say;
          ++stats_.says;
          hearing_.say(c.id, p->pos, x.message);
          // The trainer (ear on) and the online coaches hear a player's say at once.
          const std::string h = fmt::format("(hear {} (p \"{}\" {}{}) \"{}\")", m.time(), c.team, c.id.unum,
                                            c.goalie ? " goalie" : "", x.message);
          trainer_.hear(h);
          coaches_.hear(h);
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
          if (s.version < kVersionSynchSee) return;
          const double half = view_width_deg(s) / 2.0;
          s.focus_dist = std::clamp(s.focus_dist + x.dist, 0.0, kMaxFocusDist);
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
          else if (auto sd = sessions_.registry().side_of(t))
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
          c.send(protocol::to_string(protocol::ServerMessage{make_sense_body(m, *p, s)}));
        } else if constexpr (std::is_same_v<T, protocol::ScoreRequest>) {
          c.send(fmt::format("(score {} {} {})", m.time(), m.team(c.id.side).score,
                             m.team(opposite(c.id.side)).score));
        } else if constexpr (std::is_same_v<T, protocol::Done>) {
          c.done = true;
        } else if constexpr (std::is_same_v<T, protocol::Ear>) {
          if (!x.parenthesized) {  // the coach form (ear on) is an error from a player
            illegal(c);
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
          c.send(fmt::format("(ok clang (ver {} {}))", x.min, x.max));
          c.clang = ClangVersions{x.min, x.max};
          // Every online coach learns which clang versions the player understands.
          coaches_.announce_clang(c);
        } else if constexpr (std::is_same_v<T, protocol::SynchSee>) {
          s.synch_see = true;
          c.send("(ok synch_see)");
        } else if constexpr (std::is_same_v<T, protocol::GaussianSee>) {
          s.gaussian = true;
          c.send("(ok gaussian_see)");
        } else if constexpr (std::is_same_v<T, protocol::Compression>) {
          // No compression of replies here: level 0 is acknowledged, 1..9 refused, >9 ignored
          // silently as rcssserver (errors.txt E1.105).
          if (x.level == 0)
            c.send("(ok compression 0)");
          else if (x.level >= 1 && x.level <= kMaxCompressionLevel)
            c.send("(warning compression_unsupported)");
        } else if constexpr (std::is_same_v<T, protocol::Bye>) {
          sessions_.leave(c);
        } else if constexpr (std::is_same_v<T, protocol::PlayerInit> ||
                             std::is_same_v<T, protocol::Reconnect>) {
          illegal(c);
        }
      },
      cmd);
  sessions_.close_discarded();
}

}  // namespace unison::server
