#pragma once
// The online coaches on port 6002 (rcssserver Stadium::parseOnlineCoachInit, coach.cpp
// OnlineCoach): `(init TEAM [NAME] [(version V)])` -> `(init l ok)` from a port of its own; then
// change_player_type under the substitution rules, say (clang / freeform) within the coach
// message rules, eye (see_global every cycle), look, team_names, check_ball, team_graphic,
// compression, bye, done. Private to server-mini.

#include <array>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../synch_wait.hpp"
#include "unison/net/transport.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"
#include "unison/server/server_io.hpp"
#include "unison/server/substitution.hpp"

namespace unison::server {

class MatchControl;
class PlayerSessions;
struct PlayerSession;

/// A clang / freeform message of an online coach waiting for delivery (OnlineCoach queue).
struct CoachMessage {
  Cycle received = 0;
  std::string text;  ///< the message as players hear it, e.g. (freeform "hello")
};

/// One online coach.
struct OnlineCoach {
  Side side = Side::Left;
  double version = 5.0;
  std::unique_ptr<net::Transport> socket;  ///< its own port, as for players (errors.txt E1.119)
  net::Endpoint peer;
  bool connected = true;
  bool eye = false;
  SynchWait wait;
  int freeform_said = 0;
  std::optional<int> freeform_limit;  ///< say_coach_cnt_max; none (a negative value) = unlimited
  /// clang message windows (update_messages_left): messages left per type in this window.
  int define_left = 0, meta_left = 0, advice_left = 0, info_left = 0, del_left = 0, rule_left = 0;
  std::optional<Cycle> window_start;  ///< none before the first clang say
  std::deque<CoachMessage> queue;
};

class OnlineCoachPort {
 public:
  OnlineCoachPort(const Options& options, Match& match, const std::vector<PlayerType>& types,
                  PlayerSessions& sessions, std::array<TypeBook, 2>& books, MatchControl& control,
                  const SocketFactory& new_socket, ServerStats& stats);

  void set_port(std::unique_ptr<net::Transport> port) { port_ = std::move(port); }
  /// The online-coach port (6002), nullptr when there is none.
  [[nodiscard]] net::Transport* port() const { return port_.get(); }
  /// Every coach ever connected (index loops: handling may add one).
  [[nodiscard]] std::size_t size() const { return coaches_.size(); }
  OnlineCoach& operator[](std::size_t i) { return *coaches_[i]; }

  /// A datagram on 6002: an init, else an error reply.
  void handle_port(const net::Datagram& d);
  /// A datagram from a connected coach.
  void handle(OnlineCoach& co, const net::Datagram& d);

  /// Every connected coach hears `message` at once (a player's say, the referee).
  void hear(std::string_view message);
  /// Every connected coach learns which clang versions player `c` understands.
  void announce_clang(const PlayerSession& c);
  /// A substitution: the own coach hears (change_player_type U T), the other (change_player_type U).
  void announce_substitution(PlayerId id, int type);
  /// play_on began at `t` (rcssserver M_last_playon_start: the freeform windows count from it).
  void play_on_started(Cycle t) { last_playon_start_ = t; }
  /// Queued coach messages that may be heard now go to their players (OnlineCoach queue).
  void deliver_messages(std::string& buf);
  /// Coaches with their eye on: (see_global ...) and, when `think`, (think).
  void send_global_views(bool think);
  /// No connected coach with its eye on is still to say (done) this synch cycle.
  [[nodiscard]] bool all_done() const;
  /// Ends a synch cycle; returns how many coaches were given up (their eye turned off).
  int end_synch_cycle(int max_misses);

 private:
  void send(OnlineCoach& co, std::string_view text);
  void illegal(OnlineCoach& co);
  void send_init(OnlineCoach& co);
  void command(OnlineCoach& co, std::string_view text);
  void say(OnlineCoach& co, std::string_view text);
  void change_player_type(OnlineCoach& co, std::string_view text);
  void team_graphic(OnlineCoach& co, std::string_view text);

  const Options& options_;
  Match& match_;
  const std::vector<PlayerType>& types_;
  PlayerSessions& sessions_;
  std::array<TypeBook, 2>& books_;
  MatchControl& control_;
  const SocketFactory& new_socket_;
  ServerStats& stats_;
  std::unique_ptr<net::Transport> port_;
  std::vector<std::unique_ptr<OnlineCoach>> coaches_;
  Cycle last_playon_start_ = 0;  ///< rcssserver M_last_playon_start (freeform windows)
};

/// (clang (ver (p "TEAM" U[ goalie]) MIN MAX)): what a coach is told of a player's clang versions.
std::string clang_announcement(const PlayerSession& c);

}  // namespace unison::server
