// unison-logstats: match figures from any team's rcssserver logs.
//   unison-logstats FILE.rcg[.gz] [FILE.rcl[.gz]] [MORE.rcg [MORE.rcl]] ... [--json] [--csv F] [--svg F]
// Each rcg may be followed by its rcl. Every game of a batch is analysed even when another fails;
// failures are printed as "file:line: message" and make the exit status 1.

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "unison/cli/options.hpp"
#include "unison/logstats/debug_client_log.hpp"
#include "unison/logstats/decision_log.hpp"
#include "unison/logstats/events.hpp"
#include "unison/logstats/game.hpp"
#include "unison/logstats/stats.hpp"
#include "unison/logstats/svg.hpp"
#include "unison/logstats/wm_error.hpp"

namespace po = unison::cli::po;
using namespace unison;
using namespace unison::logstats;

namespace {

struct Job {
  std::string rcg, rcl;
};

bool is_rcl(const std::string& f) { return f.ends_with(".rcl") || f.ends_with(".rcl.gz"); }

/// "out.csv" for game i of n: out.csv when n == 1, else out-<i>.csv.
std::string numbered(const std::string& path, std::size_t i, std::size_t n) {
  if (n <= 1) return path;
  const auto slash = path.find_last_of('/');
  const auto dot = path.find('.', slash == std::string::npos ? 0 : slash + 1);
  if (dot == std::string::npos) return fmt::format("{}-{}", path, i + 1);
  return fmt::format("{}-{}{}", path.substr(0, dot), i + 1, path.substr(dot));
}

/// The decision logs directly in `dir`, sorted: ours (*.jsonl, *.jsonl.gz) and librcsc players'
/// debug-server logs (*.dcl, *.dcl.gz, not the coach's <team>-coach.dcl).
std::vector<std::string> decision_logs_in(const std::filesystem::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.ends_with(".jsonl") || name.ends_with(".jsonl.gz") || is_debug_client_log_name(name))
      out.push_back(it->path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description opts(
      "unison-logstats FILE.rcg[.gz] [FILE.rcl[.gz]] ... [options]\n\n"
      "Teams, score, possession, passes, shots, tackles, dribbles, interceptions, set\n"
      "pieces, offsides, penalty-area entries and disconnected players of rcssserver\n"
      "game logs (rcg v4-v6, plain or gzip), kicks from the rcl when one follows the rcg.\n\n"
      "Options");
  std::string csv, svg, side_text, decisions_dir;
  opts.add_options()("help,h", "this help")(
      "json", "print the figures as JSON (an array when several games are given)")(
      "csv", po::value(&csv), "write the event list (rcgamestats event.csv columns) to this file")(
      "svg", po::value(&svg), "draw the match (heat maps, ball path, passes, shots) into this SVG file")(
      "side", po::value(&side_text), "only this team: l or r")(
      "no-rcl", "detect kicks from the rcg state bits only, even when an rcl is given")(
      "lenient", "skip bad lines with a warning instead of failing on the first one")(
      "wm-error",
      "world-model error of the players' decision logs (*.jsonl beside the rcg, and librcsc/helios-base "
      "debug-server logs *.dcl) against the rcg: self position, body angle, ball position and velocity "
      "(ball seen in the last 3 cycles)")("decisions", po::value(&decisions_dir),
                                          "with --wm-error: read the decision logs from this folder");
  po::options_description hidden;
  std::vector<std::string> files;
  hidden.add_options()("files", po::value(&files));
  po::positional_options_description pos;
  pos.add("files", -1);
  po::variables_map vm;
  if (auto status = cli::parse({.program = "unison-logstats",
                                .visible = &opts,
                                .hidden = &hidden,
                                .positional = &pos,
                                .positional_name = "files"},
                               argc, argv, vm))
    return *status;
  OutputOptions out_opts;
  if (!side_text.empty()) {
    if (side_text == "l" || side_text == "left")
      out_opts.side = Side::Left;
    else if (side_text == "r" || side_text == "right")
      out_opts.side = Side::Right;
    else {
      std::cerr << "unison-logstats: --side must be l or r, got '" << side_text << "'\n";
      return 2;
    }
  }

  std::vector<Job> jobs;
  for (const auto& f : files) {
    if (is_rcl(f) && !jobs.empty() && jobs.back().rcl.empty())
      jobs.back().rcl = f;
    else if (is_rcl(f)) {
      std::cerr << "unison-logstats: " << f << ": an rcl must follow its rcg\n";
      return 2;
    } else
      jobs.push_back({f, {}});
  }

  const bool json = vm.count("json") > 0;
  LoadOptions load;
  load.lenient = vm.count("lenient") > 0;
  TouchOptions touch;
  touch.use_rcl = vm.count("no-rcl") == 0;
  nlohmann::json json_out = nlohmann::json::array();
  int failures = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const Job& job = jobs[i];
    auto game = load_game(job.rcg, job.rcl, load);
    if (!game) {
      ++failures;
      std::cerr << "unison-logstats: error: " << game.error().to_string() << "\n";
      if (json) json_out.push_back({{"rcg", job.rcg}, {"rcl", job.rcl}, {"error", game.error().to_string()}});
      continue;
    }
    for (const auto& w : game->warnings) std::cerr << "unison-logstats: warning: " << w.text << "\n";
    const auto touches = detect_touches(*game, touch);
    const auto events = extract_events(*game, touches);
    const auto stats = compute_stats(*game, touches, events);
    nlohmann::json j = json ? to_json(stats, out_opts) : nlohmann::json();
    if (!json) write_report(std::cout, stats, out_opts);
    if (vm.count("wm-error")) {
      const auto dir = decisions_dir.empty() ? std::filesystem::path(job.rcg).parent_path()
                                             : std::filesystem::path(decisions_dir);
      std::vector<DecisionLog> logs;
      for (const auto& path : decision_logs_in(dir.empty() ? std::filesystem::path(".") : dir)) {
        auto l = read_any_decision_log(path);
        if (!l) {
          std::cerr << "unison-logstats: warning: " << l.error().to_string() << "\n";
          continue;
        }
        std::size_t cut = 0;
        for (const auto& w : l->warnings) {
          if (w.text.find("last line cut off") != std::string::npos)
            ++cut;
          else
            std::cerr << "unison-logstats: warning: " << w.text << "\n";
        }
        if (cut > 0) std::cerr << "unison-logstats: note: " << path << ": last line cut off, skipped\n";
        logs.push_back(std::move(*l));
      }
      if (logs.empty())
        std::cerr << "unison-logstats: --wm-error: no decision logs in " << dir.string() << "\n";
      const auto wm = world_model_error(*game, logs);
      if (json)
        j["wm_error"] = to_json(wm);
      else
        write_wm_report(std::cout, wm);
    }
    if (json) json_out.push_back(std::move(j));
    if (!csv.empty()) {
      const std::string path = numbered(csv, i, jobs.size());
      std::ofstream f(path);
      write_events_csv(f, events, out_opts);
      if (!f) {
        ++failures;
        std::cerr << "unison-logstats: error: cannot write " << path << "\n";
      }
    }
    if (!svg.empty()) {
      const std::string path = numbered(svg, i, jobs.size());
      std::ofstream f(path);
      SvgOptions so;
      so.side = out_opts.side;
      write_svg(f, *game, events, so);
      if (!f) {
        ++failures;
        std::cerr << "unison-logstats: error: cannot write " << path << "\n";
      }
    }
  }
  if (json) std::cout << (json_out.size() == 1 ? json_out[0] : json_out).dump(2) << "\n";
  if (failures > 0)
    std::cerr << fmt::format("unison-logstats: {} of {} game(s) failed\n", failures, jobs.size());
  return failures > 0 ? 1 : 0;
}
