// unison-passstats: the paper's pass-match quotient and go2ball statistics of played games.
//   unison-passstats RUN_DIR|GAME_DIR|FILE.rcg ... [--json] [--per-game] [--window N]
// Every folder below the arguments that holds one rcg is a game; its *.jsonl[.gz] are the decision
// logs. Folders of several runs (also copied back from other machines) can be given together.
// A game that cannot be read is reported as "file:line: message" and the others are still analysed.

#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "unison/cli/options.hpp"
#include "unison/passstats/passstats.hpp"

namespace po = unison::cli::po;
using namespace unison;
using namespace unison::passstats;

int main(int argc, char** argv) {
  po::options_description opts(
      "unison-passstats RUN_DIR|GAME_DIR|FILE.rcg ... [options]\n\n"
      "Pass-match quotient (of the passes played, the share whose chosen receiver itself decided\n"
      "receive_pass for that passer within +-1 cycle), passes, goals per game and the go2ball\n"
      "statistics of the paper, per team, over all games found below the arguments.\n\n"
      "Options");
  AnalysisOptions ao;
  opts.add_options()("help,h", "this help")("json", "print JSON instead of the table")(
      "per-game", "also list each game (the JSON always has them)")(
      "window", po::value(&ao.window)->default_value(1), "[cycles] receive_pass within t-window..t+window")(
      "quiet,q", "do not print warnings about bad lines");
  po::options_description hidden;
  std::vector<std::string> roots;
  hidden.add_options()("roots", po::value(&roots));
  po::positional_options_description pos;
  pos.add("roots", -1);
  po::variables_map vm;
  if (auto status = cli::parse({.program = "unison-passstats",
                                .visible = &opts,
                                .hidden = &hidden,
                                .positional = &pos,
                                .positional_name = "roots"},
                               argc, argv, vm))
    return *status;
  if (ao.window < 0) {
    std::cerr << "unison-passstats: --window must be >= 0\n";
    return 2;
  }
  const bool quiet = vm.count("quiet") > 0;
  std::vector<std::string> notes;
  const auto files = find_games(roots, notes);
  for (const auto& n : notes) std::cerr << "unison-passstats: " << n << "\n";
  std::vector<GameResult> games;
  nlohmann::json failed = nlohmann::json::array();
  for (const auto& f : files) {
    auto r = analyse_files(f, ao);
    if (!r) {
      std::cerr << "unison-passstats: error: " << r.error().to_string() << "\n";
      failed.push_back({{"rcg", f.rcg}, {"error", r.error().to_string()}});
      continue;
    }
    if (!quiet) {
      // A player killed while writing leaves its last line cut: one note per game, not per file.
      std::size_t shown = 0, cut = 0;
      for (const auto& w : r->warnings) {
        if (w.find(": last line cut off") != std::string::npos)
          ++cut;
        else if (shown++ < 20)
          std::cerr << "unison-passstats: warning: " << w << "\n";
      }
      if (shown > 20)
        std::cerr << fmt::format("unison-passstats: warning: ... {} more in {}\n", shown - 20, f.dir);
      if (cut > 0)
        std::cerr << fmt::format(
            "unison-passstats: note: {}: {} decision log(s) end in a cut-off line (skipped)\n", f.dir, cut);
    }
    games.push_back(std::move(*r));
  }
  const auto teams = aggregate(games);
  if (vm.count("json")) {
    nlohmann::json j;
    j["teams"] = nlohmann::json::array();
    for (const auto& t : teams) j["teams"].push_back(to_json(t, ao.cycle_seconds));
    j["games"] = nlohmann::json::array();
    for (const auto& g : games) j["games"].push_back(to_json(g));
    j["failed"] = failed;
    std::cout << j.dump(2) << "\n";
  } else {
    write_report(std::cout, games, teams, vm.count("per-game") > 0, ao.cycle_seconds);
  }
  if (files.empty()) std::cerr << "unison-passstats: no game logs found\n";
  if (!failed.empty())
    std::cerr << fmt::format("unison-passstats: {} of {} game(s) failed\n", failed.size(), files.size());
  return files.empty() || !failed.empty() ? 1 : 0;
}
