#pragma once
// The small statistics of match series: mean with a Student-t 95% confidence interval (what
// autotest2d prints for goals: mean +- t * sd / sqrt(n)), a Wilson interval for shares, and the
// win/draw/loss table of a run of games (the per-game summary.json that scripts/match.sh writes).

#include <cstddef>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "unison/base/expected.hpp"

namespace unison::passstats {

/// Two-sided 97.5% quantile of Student's t with `df` degrees of freedom (df >= 1): table values
/// for df 1..30, interpolation in 1/df above, 1.959964 as df -> infinity.
double t_quantile_975(int df);

struct MeanCI {
  std::size_t n = 0;
  double mean = 0;
  double sd = 0;    ///< sample standard deviation (n - 1)
  double half = 0;  ///< half width of the 95% interval; 0 when n < 2
  [[nodiscard]] double lo() const { return mean - half; }
  [[nodiscard]] double hi() const { return mean + half; }
};
MeanCI mean_ci(const std::vector<double>& values);

/// A share k/n with its 95% Wilson score interval (good for shares near 0 or 1 and small n).
struct Share {
  long k = 0, n = 0;
  double p = 0, lo = 0, hi = 0;
};
Share wilson(long k, long n);

/// "1.23 +- 0.45".
std::string format_ci(const MeanCI& m, int digits = 2);

// ------------------------------------------------------------------ runs of games

/// One game of a run: the summary.json that match.sh writes into each game folder.
struct GameSummary {
  std::string dir;
  std::string left, right;
  int score_l = 0, score_r = 0;
  int cycles = 0;
  double wall_s = 0;
  std::optional<long long> seed;
  bool ok = true;     ///< false: the game did not finish (server failed, no rcg)
  std::string error;  ///< why, when !ok
};

/// True for the summary.json of a whole run (it has "games"), which sits above the games' own.
bool is_run_summary(const std::string& path);
/// Parses a game's summary.json (errors name the file and the field).
Expected<GameSummary> read_game_summary(const std::string& path);

struct RunSummary {
  std::vector<GameSummary> games;  ///< in the order given (failed games included)
  int played = 0, failed = 0;
  int wins = 0, draws = 0, losses = 0;  ///< of the left team
  MeanCI goals_l, goals_r, goal_diff;   ///< over the games played
  Share win_share;                      ///< wins / played
  long long cycles = 0;
  double wall_s = 0;
  std::string left, right;  ///< team names ("A/B" if they changed within the run)
};
RunSummary summarize_run(std::vector<GameSummary> games);

nlohmann::json to_json(const RunSummary& s);
/// The per-game table, then W/D/L and the mean goals with their 95% intervals.
void write_run_table(std::ostream& out, const RunSummary& s);

}  // namespace unison::passstats
