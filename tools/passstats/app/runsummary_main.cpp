// unison-runsummary: the results of a run of matches (scripts/match.sh) and their statistics.
//   unison-runsummary RUN_DIR ... [--json] [--write FILE]
// Reads every <game>/summary.json below the arguments (several runs, e.g. the folders of a study
// spread over machines, can be given together), prints one line per game, W/D/L of the left team,
// mean goals with a Student-t 95% confidence interval; --write also stores the run summary as JSON.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "unison/cli/options.hpp"
#include "unison/passstats/summary.hpp"

namespace po = unison::cli::po;
namespace fs = std::filesystem;
using namespace unison;
using namespace unison::passstats;

int main(int argc, char** argv) {
  po::options_description opts("unison-runsummary RUN_DIR ... [options]\n\nOptions");
  std::string write;
  opts.add_options()("help,h", "this help")("json", "print the run summary as JSON")(
      "write", po::value(&write), "also write the run summary JSON to this file");
  po::options_description hidden;
  std::vector<std::string> roots;
  hidden.add_options()("roots", po::value(&roots));
  po::positional_options_description pos;
  pos.add("roots", -1);
  po::variables_map vm;
  if (auto status = cli::parse({.program = "unison-runsummary",
                                .visible = &opts,
                                .hidden = &hidden,
                                .positional = &pos,
                                .positional_name = "roots"},
                               argc, argv, vm))
    return *status;
  std::vector<std::string> paths;
  for (const auto& root : roots) {
    std::error_code ec;
    if (fs::is_regular_file(root, ec)) {
      paths.push_back(root);
      continue;
    }
    if (!fs::is_directory(root, ec)) {
      std::cerr << "unison-runsummary: " << root << ": no such file or folder\n";
      continue;
    }
    for (fs::recursive_directory_iterator it(root, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().filename() == "summary.json") paths.push_back(it->path().string());
    }
  }
  std::sort(paths.begin(), paths.end());
  std::vector<GameSummary> games;
  int bad = 0;
  for (const auto& p : paths) {
    if (is_run_summary(p)) continue;  // a run's own summary.json, above its games
    auto g = read_game_summary(p);
    if (!g) {
      ++bad;
      std::cerr << "unison-runsummary: error: " << g.error().to_string() << "\n";
      continue;
    }
    if (g->dir.empty()) g->dir = fs::path(p).parent_path().string();
    games.push_back(std::move(*g));
  }
  const RunSummary s = summarize_run(std::move(games));
  const nlohmann::json j = to_json(s);
  if (vm.count("json"))
    std::cout << j.dump(2) << "\n";
  else
    write_run_table(std::cout, s);
  if (!write.empty()) {
    std::ofstream f(write);
    f << j.dump(2) << "\n";
    if (!f) {
      std::cerr << "unison-runsummary: cannot write " << write << "\n";
      return 1;
    }
  }
  if (s.games.empty()) {
    std::cerr << "unison-runsummary: no game summary.json found\n";
    return 1;
  }
  return bad > 0 ? 1 : 0;
}
