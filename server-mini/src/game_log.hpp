#pragma once
// The game logs: the rcg (server::game_logging; parameters, shows, play modes, team lines, msg
// lines) and the rcl (server::text_logging; what players said and what the referee announced),
// written as "incomplete.rcg"/".rcl" and renamed rcssserver-style at the end. Private to
// server-mini.

#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/logio/rcg.hpp"
#include "unison/logio/rcl.hpp"
#include "unison/protocol/monitor.hpp"
#include "unison/server/match.hpp"
#include "unison/server/options.hpp"

namespace unison::server {

class PlayerSessions;
struct PlayerSession;

/// The show of the current state: ball, players in l1..r11 order with their rcg state bits,
/// view, focus, stamina and command counts (rcssserver's dispinfo / rcg show).
protocol::ShowRecord build_show(const Match& m, const PlayerSessions& sessions);
/// The team names ("null" when absent) and scores.
protocol::TeamScores team_scores(const Match& m);

class GameLog {
 public:
  GameLog(const Options& options, const Match& match, const std::vector<PlayerType>& types);

  /// Opens the logs that are switched on; `start` is the wall time the match started (names).
  Expected<void> open(std::chrono::system_clock::time_point start);
  /// Writes the result, closes and renames the logs. Idempotent. Returns the final rcg path
  /// (empty when not logging).
  Expected<std::string> close();

  /// rcl: a player's datagram as received.
  void player_said(const PlayerSession& from, std::string_view text);
  /// rcl: a referee message the players hear (rcssserver writes goal_l_N, not the goal_l mode).
  void referee(const RefereeEvent& e);
  /// rcg: a play-mode change, written with the next show.
  void mode_changed(PlayMode mode) { pending_modes_.push_back(mode); }
  /// rcg: a (msg T 1 "...") line.
  void message(Cycle time, std::string text);
  /// rcg: the show of this step, after the latest mode change and a changed team line.
  void write_show(const PlayerSessions& sessions);

 private:
  const Options& options_;
  const Match& match_;
  const std::vector<PlayerType>& types_;
  std::optional<logio::RcgWriter> rcg_;
  std::optional<logio::RclWriter> rcl_;
  std::string rcg_tmp_path_, rcl_tmp_path_, rcg_dir_, rcl_dir_, log_suffix_rcg_, log_suffix_rcl_;
  std::chrono::system_clock::time_point start_time_{};
  std::vector<PlayMode> pending_modes_;  ///< mode changes not yet in the rcg
  std::optional<PlayMode> last_mode_written_;
  std::optional<protocol::TeamScores> last_team_written_;
  bool closed_ = false;
};

}  // namespace unison::server
