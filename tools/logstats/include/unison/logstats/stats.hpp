#pragma once
// Match figures from touches and events (loganalyzer3's output and more), and their output forms:
// a readable text report, JSON, and the rcgamestats event CSV.
//
// Possession (loganalyzer3 calculation/calculate.py): the "dominating" side is the side of the last
// successful touch, neutral when both teams touched the ball in the same step, reset to neutral
// whenever the play mode changes (the referee's calls). Possession of a team = the play_on shows
// during which it dominated / all play_on shows; `neutral` is the rest.

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "unison/logstats/events.hpp"
#include "unison/logstats/game.hpp"

namespace unison::logstats {

struct TeamStats {
  std::string name;
  int goals = 0;
  int possession_cycles = 0;  ///< play_on shows this team dominated
  int kicks = 0, kick_faults = 0;
  int passes = 0, passes_ok = 0, passes_failed = 0;
  std::array<int, 4> passes_by_direction{};  ///< successful passes, indexed by Direction
  int shots = 0, shots_scored = 0;
  int tackles = 0, tackles_ok = 0, tackles_failed = 0;
  int catches = 0;
  int dribbles = 0, multi_touches = 0;
  int interceptions = 0;
  int out_of_bounds = 0;  ///< own last touch before a kick-in, corner or goal kick
  /// Set pieces awarded to this team: kick_off, kick_in, free_kick (also indirect and after a
  /// goalie catch), corner_kick, goal_kick, penalty_kick.
  int kick_offs = 0, kick_ins = 0, free_kicks = 0, corner_kicks = 0, goal_kicks = 0, penalty_kicks = 0;
  int fouls = 0;     ///< foul_charge / foul_push committed
  int offsides = 0;  ///< offside_l for the left team
  int back_passes = 0, free_kick_faults = 0, catch_faults = 0;
  int yellow_cards = 0, red_cards = 0;
  int penalty_area_entries = 0;  ///< play_on entries of the ball into the OPPONENT's penalty area
  std::vector<std::pair<Unum, Cycle>> disconnected;  ///< players gone from the field, and when
};

struct MatchStats {
  std::string rcg, rcl;
  int version = 0;
  Cycle last_time = 0;
  int shows = 0;
  bool finished = false;  ///< time_over reached (false: a partial log)
  std::string result;     ///< the result message, if any
  int play_on_cycles = 0;
  int neutral_cycles = 0;          ///< play_on shows nobody dominated
  std::array<TeamStats, 2> teams;  ///< [0] left, [1] right
  int touches = 0;                 ///< successful touches
  int contested_steps = 0;         ///< steps in which both teams touched the ball
  bool from_rcl = false;
  [[nodiscard]] const TeamStats& team(Side s) const { return teams[s == Side::Right ? 1 : 0]; }
  [[nodiscard]] double possession(Side s) const {
    return play_on_cycles > 0 ? 100.0 * team(s).possession_cycles / play_on_cycles : 0.0;
  }
};

MatchStats compute_stats(const GameLog& game, const std::vector<Touch>& touches,
                         const std::vector<Event>& events);

/// The per-play_on-show dominating side (Left, Right, Neutral; Neutral outside play_on), index = frame.
std::vector<Side> dominance(const GameLog& game, const std::vector<Touch>& touches);

/// Options for the outputs: `side` restricts the report/CSV to one team (Neutral = both).
struct OutputOptions {
  Side side = Side::Neutral;
};

nlohmann::json to_json(const MatchStats& s, const OutputOptions& o = {});
void write_report(std::ostream& out, const MatchStats& s, const OutputOptions& o = {});
/// The rcgamestats event CSV with its header line.
void write_events_csv(std::ostream& out, const std::vector<Event>& events, const OutputOptions& o = {});

}  // namespace unison::logstats
