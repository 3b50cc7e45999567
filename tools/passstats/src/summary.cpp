#include "unison/passstats/summary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <ostream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace unison::passstats {

double t_quantile_975(int df) {
  // t_{0.975}(df), df = 1..30 (standard tables).
  static constexpr std::array<double, 30> kTable{
      12.706205, 4.302653, 3.182446, 2.776445, 2.570582, 2.446912, 2.364624, 2.306004, 2.262157, 2.228139,
      2.200985,  2.178813, 2.160369, 2.144787, 2.131450, 2.119905, 2.109816, 2.100922, 2.093024, 2.085963,
      2.079614,  2.073873, 2.068658, 2.063899, 2.059539, 2.055529, 2.051831, 2.048407, 2.045230, 2.042272};
  if (df < 1) return std::nan("");
  if (df <= 30) return kTable[static_cast<std::size_t>(df - 1)];
  // Above 30 the quantile is almost linear in 1/df: 40 -> 2.021075, 60 -> 2.000298, 120 -> 1.979930.
  static constexpr std::array<std::pair<double, double>, 5> kTail{
      {{30, 2.042272}, {40, 2.021075}, {60, 2.000298}, {120, 1.979930}, {1e300, 1.959964}}};
  const double x = 1.0 / df;
  for (std::size_t i = 0; i + 1 < kTail.size(); ++i) {
    const double x0 = 1.0 / kTail[i].first, x1 = 1.0 / kTail[i + 1].first;
    if (x <= x0 && x >= x1)
      return kTail[i + 1].second + (kTail[i].second - kTail[i + 1].second) * (x - x1) / (x0 - x1);
  }
  return 1.959964;
}

MeanCI mean_ci(const std::vector<double>& values) {
  MeanCI m;
  m.n = values.size();
  if (m.n == 0) return m;
  double sum = 0;
  for (double v : values) sum += v;
  m.mean = sum / static_cast<double>(m.n);
  if (m.n < 2) return m;
  double ss = 0;
  for (double v : values) ss += (v - m.mean) * (v - m.mean);
  m.sd = std::sqrt(ss / static_cast<double>(m.n - 1));
  m.half = t_quantile_975(static_cast<int>(m.n) - 1) * m.sd / std::sqrt(static_cast<double>(m.n));
  return m;
}

Share wilson(long k, long n) {
  Share s;
  s.k = k;
  s.n = n;
  if (n <= 0) return s;
  constexpr double z = 1.959964;
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(k) / nn;
  s.p = p;
  const double denom = 1.0 + z * z / nn;
  const double centre = (p + z * z / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z * z / (4.0 * nn * nn)) / denom;
  s.lo = std::max(0.0, centre - half);
  s.hi = std::min(1.0, centre + half);
  return s;
}

std::string format_ci(const MeanCI& m, int digits) {
  if (m.n == 0) return "-";
  if (m.n < 2) return fmt::format("{:.{}f}", m.mean, digits);
  return fmt::format("{:.{}f} +- {:.{}f}", m.mean, digits, m.half, digits);
}

bool is_run_summary(const std::string& path) {
  std::ifstream in(path);
  const auto j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.contains("games") && !j.contains("score");
}

Expected<GameSummary> read_game_summary(const std::string& path) {
  std::ifstream in(path);
  if (!in) return unexpected("cannot open", path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return unexpected(std::string("not JSON: ") + e.what(), path);
  }
  if (!j.is_object()) return unexpected("not a JSON object", path);
  GameSummary g;
  try {
    g.dir = j.value("dir", std::string());
    g.ok = j.value("ok", true);
    g.error = j.value("error", std::string());
    if (j.contains("seed") && j["seed"].is_number_integer()) g.seed = j["seed"].get<long long>();
    g.wall_s = j.value("wall_s", 0.0);
    if (!g.ok) return g;
    const auto& teams = j.at("teams");
    g.left = teams.at(0).get<std::string>();
    g.right = teams.at(1).get<std::string>();
    const auto& score = j.at("score");
    g.score_l = score.at(0).get<int>();
    g.score_r = score.at(1).get<int>();
    g.cycles = j.value("cycles", 0);
  } catch (const nlohmann::json::exception& e) {
    return unexpected(std::string("bad field: ") + e.what(), path);
  }
  return g;
}

RunSummary summarize_run(std::vector<GameSummary> games) {
  RunSummary s;
  std::vector<double> gl, gr, gd;
  for (const auto& g : games) {
    s.wall_s += g.wall_s;
    if (!g.ok) {
      ++s.failed;
      continue;
    }
    ++s.played;
    s.cycles += g.cycles;
    gl.push_back(g.score_l);
    gr.push_back(g.score_r);
    gd.push_back(g.score_l - g.score_r);
    if (g.score_l > g.score_r)
      ++s.wins;
    else if (g.score_l == g.score_r)
      ++s.draws;
    else
      ++s.losses;
    if (s.left.empty())
      s.left = g.left;
    else if (s.left != g.left && s.left.find('/') == std::string::npos)
      s.left += "/" + g.left;
    if (s.right.empty())
      s.right = g.right;
    else if (s.right != g.right && s.right.find('/') == std::string::npos)
      s.right += "/" + g.right;
  }
  s.goals_l = mean_ci(gl);
  s.goals_r = mean_ci(gr);
  s.goal_diff = mean_ci(gd);
  s.win_share = wilson(s.wins, s.played);
  s.games = std::move(games);
  return s;
}

namespace {
nlohmann::json ci_json(const MeanCI& m) {
  return {{"n", m.n}, {"mean", m.mean}, {"sd", m.sd}, {"ci95", {m.lo(), m.hi()}}};
}
}  // namespace

nlohmann::json to_json(const RunSummary& s) {
  nlohmann::json games = nlohmann::json::array();
  for (const auto& g : s.games) {
    nlohmann::json j{{"dir", g.dir}, {"ok", g.ok}, {"wall_s", g.wall_s}};
    if (g.seed) j["seed"] = *g.seed;
    if (g.ok) {
      j["teams"] = {g.left, g.right};
      j["score"] = {g.score_l, g.score_r};
      j["cycles"] = g.cycles;
    } else {
      j["error"] = g.error;
    }
    games.push_back(std::move(j));
  }
  return {{"teams", {s.left, s.right}},
          {"played", s.played},
          {"failed", s.failed},
          {"wins", s.wins},
          {"draws", s.draws},
          {"losses", s.losses},
          {"win_share", {{"p", s.win_share.p}, {"ci95", {s.win_share.lo, s.win_share.hi}}}},
          {"goals_left", ci_json(s.goals_l)},
          {"goals_right", ci_json(s.goals_r)},
          {"goal_difference", ci_json(s.goal_diff)},
          {"cycles", s.cycles},
          {"wall_s", s.wall_s},
          {"games", std::move(games)}};
}

void write_run_table(std::ostream& out, const RunSummary& s) {
  out << fmt::format("{:<28} {:>6} {:>7} {:>8} {:>8}  {}\n", "game", "seed", "score", "cycles", "wall s",
                     "teams");
  for (const auto& g : s.games) {
    const std::string seed = g.seed ? std::to_string(*g.seed) : "-";
    std::string name = g.dir;
    if (const auto slash = name.find_last_of('/'); slash != std::string::npos && slash + 1 < name.size())
      name = name.substr(slash + 1);
    if (!g.ok) {
      out << fmt::format("{:<28} {:>6} {:>7} {:>8} {:>8.1f}  FAILED: {}\n", name, seed, "-", "-", g.wall_s,
                         g.error);
      continue;
    }
    out << fmt::format("{:<28} {:>6} {:>7} {:>8} {:>8.1f}  {} vs {}\n", name, seed,
                       fmt::format("{}-{}", g.score_l, g.score_r), g.cycles, g.wall_s, g.left, g.right);
  }
  out << fmt::format("\n{} vs {}: {} game(s) played, {} failed\n", s.left.empty() ? "?" : s.left,
                     s.right.empty() ? "?" : s.right, s.played, s.failed);
  if (s.played == 0) return;
  out << fmt::format("W/D/L (left): {}/{}/{}   win rate {:.1f}% (95% CI {:.1f}-{:.1f}%)\n", s.wins, s.draws,
                     s.losses, 100 * s.win_share.p, 100 * s.win_share.lo, 100 * s.win_share.hi);
  out << fmt::format("mean goals: {} {} : {} {}   (95% CI, Student t)\n", s.left, format_ci(s.goals_l),
                     format_ci(s.goals_r), s.right);
  out << fmt::format("goal difference: {}\n", format_ci(s.goal_diff));
  out << fmt::format(
      "cycles: {}   wall: {:.1f} s{}\n", s.cycles, s.wall_s,
      s.wall_s > 0 ? fmt::format("   ({:.0f} cycles/s over all games)", s.cycles / s.wall_s) : "");
}

}  // namespace unison::passstats
