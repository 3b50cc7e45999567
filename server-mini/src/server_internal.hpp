#pragma once
// Server's per-connection records, shared by the translation units that implement Server
// (server.cpp: players and the scheduler; coach/trainer.cpp, coach/online_coach.cpp,
// monitor/monitor.cpp). Private to server-mini.

#include <deque>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "unison/net/transport.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/server/server.hpp"

namespace unison::server {

struct Server::Client {
  PlayerId id{};
  bool goalie = false;
  std::string team;
  std::unique_ptr<net::Transport> socket;
  net::Endpoint peer;
  SensorState sensor;
  bool connected = true;  ///< false after (bye) or when given up in synch mode
  bool done = false;      ///< (done) received this synch cycle
  bool waited = false;    ///< sent (think) this synch cycle: its (done) is waited for
  int misses = 0;         ///< consecutive synch cycles without (done)
  bool ear_our = true, ear_opp = true;
  bool partial_our = false, partial_opp = false;  ///< (ear (on ... partial)): short forms only
  int hear_cap_our = 1, hear_cap_opp = 1;         ///< hear capacity per team (hear_max)
  double see_acc_ms = 0.0;           ///< real-time mode without synch_see: time towards the next see
  int see_count = 0;                 ///< synch_see: cycles since the last see (rcssserver M_sendcnt)
  bool hold = false;                 ///< send_sensors: messages go to the outbox until flush()
  std::vector<std::string> outbox;   ///< NUL-terminated messages held (buffers reused)
  std::size_t outbox_n = 0;          ///< how many of outbox are held
  int clang_min = 0, clang_max = 0;  ///< (clang (ver MIN MAX)); 0 0 = never sent
  /// Synch mode: the cycle's commands, executed at the end of the cycle in player order (see
  /// Server::run_synch_cycle) so that the same commands give the same match.
  std::vector<protocol::PlayerCommand> queued;
};

/// A clang / freeform message of an online coach waiting for delivery (OnlineCoach queue).
struct CoachMessage {
  Cycle received = 0;
  std::string text;  ///< the message as players hear it, e.g. (freeform "hello")
};

struct Server::Coach {
  Side side = Side::Left;
  double version = 5.0;
  std::unique_ptr<net::Transport> socket;  ///< its own port, as for players (errors.txt E1.119)
  net::Endpoint peer;
  bool connected = true;
  bool eye = false;
  bool done = false;
  int misses = 0;
  int freeform_said = 0;
  int freeform_allowed = 0;  ///< say_coach_cnt_max (negative: unlimited)
  /// clang message windows (update_messages_left): messages left per type in this window.
  int define_left = -1, meta_left = -1, advice_left = -1, info_left = -1, del_left = -1, rule_left = -1;
  Cycle window_start = -1;
  std::deque<CoachMessage> queue;
};

/// The trainer (offline coach) on the coach port 6001 (coach.cpp Coach).
struct Server::Trainer {
  double version = 3.0;
  std::unique_ptr<net::Transport> socket;
  net::Endpoint peer;
  bool eye = false;
  bool ear = false;
  bool done = false;
  int misses = 0;
};

struct Server::Monitor {
  int version = 1;
  std::unique_ptr<net::Transport> socket;
  net::Endpoint peer;
};

namespace detail {
/// Bytes rcssserver's text protocol never carries: control characters other than tab/newline/
/// carriage return, and anything >= 0x7f. Such datagrams are dropped (and counted).
bool is_binary(std::string_view s);
}  // namespace detail

}  // namespace unison::server
