#pragma once
// The paper's coordination measures (Buck, Schmitt, Beetz, section 4) from a game's rcg/rcl and the players'
// decision logs (agent/decision-log.md).
//
// Pass-match quotient (4.1). The passes are the logstats library's Pass events (two consecutive
// touches of different players of one team with the play running between them, completed, or
// failed: intercepted by the opponent). For each pass kicked at cycle t (the rcl time of the kick
// command = the decision record t of the passer):
//  - planned: the passer's record at t has task pass2player with a partner k (the receiver it chose);
//    otherwise the pass is unplanned (a dribble or clear_ball that reached a teammate) or, without a
//    record of the passer at t, no_record. Only planned passes enter the quotient.
//  - expecting: the teammates r != passer whose record at some t' in t-1..t+1 (the paper's 0.1 s)
//    has task receive_pass with partner = the passer.
//  - matched: k is among them. A planned pass nobody expected counts in `nobody`, one that others
//    but not k expected in `other_expected`; `several` counts planned passes expected by more than
//    one teammate (matched when k is one of them: the passer's choice was expected).
//  quotient = matched / planned. Passes kicked inside a communication breakdown window (the rcg's
//  comm_breakdown messages) are counted again in the *_breakdown fields.
//
// go2ball statistics (4.2), over the play_on cycles of the rcg (cycles t whose show is play_on and
// which have at least one record of the team; each player's last record of t):
//  - handling[0|1|2]: cycles in which 0, 1, more than 1 players execute a ball-handling task
//    (go2ball, shoot2goal, pass2player, dribble, clear_ball); go2ball[...] the same for go2ball alone;
//  - runs: maximal stretches of consecutive play_on cycles in which one player executes a
//    ball-handling task (go2ball_runs: go2ball); a stoppage or a missing cycle ends every run. The
//    mean run length x cycle_seconds is the paper's "average time one robot performs go2ball or
//    handles the ball without being interrupted" (3.35 s);
//  - stuck: cycles with a player that believes itself stuck (`stuck`: true); stuck_chosen: of those,
//    cycles in which a teammate's `assignment` gives a stuck player go2ball ("a robot that is stuck
//    is determined to go for the ball by the other robots", 0.25% of the time); stuck_self: a stuck
//    player executes go2ball itself (the measure for logs without `assignment`).

#include <array>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "unison/base/expected.hpp"
#include "unison/base/ids.hpp"
#include "unison/logstats/decision_log.hpp"
#include "unison/logstats/events.hpp"
#include "unison/logstats/game.hpp"
#include "unison/passstats/summary.hpp"

namespace unison::passstats {

using logstats::DecisionLog;
using logstats::GameLog;

// ------------------------------------------------------------------ finding games

struct GameFiles {
  std::string dir;
  std::string rcg, rcl;                    ///< rcl empty when there is none
  std::vector<std::string> decision_logs;  ///< *.jsonl / *.jsonl.gz of the game folder
};

/// The games under `roots` (folders searched recursively, or rcg files): every folder with one
/// finished rcg (`*.rcg`, `*.rcg.gz`; not rcssserver's `incomplete.rcg`) is a game, its decision
/// logs are the *.jsonl[.gz] in that folder and in its subfolders that hold no rcg. A folder with
/// several rcgs gives one game per rcg without decision logs (which of them they belong to is not
/// known) and a note in `notes`. Sorted by path.
std::vector<GameFiles> find_games(const std::vector<std::string>& roots, std::vector<std::string>& notes);

// ------------------------------------------------------------------ per game

enum class PassOutcome : std::uint8_t { Matched, NobodyExpected, OtherExpected, Unplanned, NoRecord };
std::string_view to_string(PassOutcome o);

struct PassCheck {
  Cycle t = 0;
  PlayerId passer;
  PlayerId to;  ///< who touched the ball next (an opponent for a failed pass)
  bool completed = false;
  std::optional<int> chosen;  ///< the passer's partner at t (planned passes)
  std::vector<Unum> expecting;
  bool in_breakdown = false;
  PassOutcome outcome = PassOutcome::NoRecord;
};

struct PassMatchStats {
  long passes = 0, completed = 0, failed = 0;
  long planned = 0, matched = 0;
  long nobody = 0, other_expected = 0, several = 0;
  long unplanned = 0, no_record = 0;
  long chosen_received = 0;  ///< planned completed passes the chosen partner received
  long planned_breakdown = 0, matched_breakdown = 0;
  [[nodiscard]] double quotient() const;  ///< matched / planned, NaN without planned passes
  PassMatchStats& operator+=(const PassMatchStats& o);
};

struct Go2BallStats {
  long cycles = 0;
  std::array<long, 3> handling{};  ///< cycles with 0, 1, >1 ball-handling players
  std::array<long, 3> go2ball{};   ///< the same for go2ball alone
  long runs = 0, run_cycles = 0;
  long go2ball_runs = 0, go2ball_run_cycles = 0;
  long stuck_cycles = 0, stuck_chosen = 0, stuck_self = 0;
  long assignment_cycles = 0;  ///< cycles with at least one record carrying `assignment`
  long missing = 0;  ///< player-cycles without a record (a player of the team that logged nothing at t)
  Go2BallStats& operator+=(const Go2BallStats& o);
};

struct TeamResult {
  Side side = Side::Neutral;
  std::string name;
  int goals = 0, conceded = 0;
  int logs = 0;              ///< decision logs of this team (0: no pass/go2ball figures)
  std::string strategy;      ///< from the records ("" if not logged)
  std::optional<bool> comm;  ///< from the records
  PassMatchStats pass;
  Go2BallStats go;
};

struct GameResult {
  std::string dir, rcg;
  Cycle last_time = 0;
  std::vector<logstats::CommBreakdown> breakdowns;
  std::array<TeamResult, 2> teams;  ///< [0] left, [1] right
  std::vector<PassCheck> checks;    ///< every pass of both teams with decision logs
  std::vector<std::string> warnings;
};

struct AnalysisOptions {
  int window = 1;              ///< [cycles] t-1..t+1 (the paper's 0.1 s)
  double cycle_seconds = 0.1;  ///< rcssserver's simulator_step
};

GameResult analyse_game(const GameLog& game, const std::vector<logstats::Event>& events,
                        const std::vector<DecisionLog>& logs, const AnalysisOptions& options = {});

/// Loads the rcg/rcl (lenient: bad lines become warnings) and the decision logs (a decision log
/// that cannot be read is a warning), then analyse_game(). Error: the rcg cannot be read.
Expected<GameResult> analyse_files(const GameFiles& files, const AnalysisOptions& options = {});

// ------------------------------------------------------------------ over games

struct TeamAggregate {
  std::string name;
  int games = 0, games_logged = 0;
  PassMatchStats pass;  ///< summed over the games with decision logs
  Go2BallStats go;
  std::vector<double> goals, conceded;  ///< per game
  std::vector<double> quotients;        ///< per game with planned passes
  std::vector<double> one_handler;      ///< per game with play_on cycles: share with exactly one on the ball
  MeanCI goals_ci, conceded_ci, quotient_ci, one_handler_ci;
  Share quotient_pooled;  ///< matched / planned over all games, Wilson interval
};

/// One entry per team name, in order of first appearance.
std::vector<TeamAggregate> aggregate(const std::vector<GameResult>& games);

nlohmann::json to_json(const GameResult& g);
nlohmann::json to_json(const TeamAggregate& a, double cycle_seconds = 0.1);
/// Readable table of the aggregates (and of each game when `per_game`).
void write_report(std::ostream& out, const std::vector<GameResult>& games,
                  const std::vector<TeamAggregate>& teams, bool per_game, double cycle_seconds = 0.1);

}  // namespace unison::passstats
