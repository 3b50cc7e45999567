// unison-wmreplay: re-runs the world model of a recorded player (unison-player --log-dir DIR
// --transcript) on exactly the datagrams it received, with the commands it sent, and writes a
// decision log with the replayed estimates (<out>/<team>-<unum>.jsonl: the world fields of
// agent/decision-log.md; the decision fields are empty). With the game's rcg and rcl linked into
// OUT, unison-logstats OUT/*.rcg OUT/*.rcl --wm-error then measures the estimate of a changed
// world model against the same ground truth and the same input: paired comparisons of estimator
// variants without the game-to-game spread of new matches.
//
//   unison-wmreplay --out DIR [--set NAME=VALUE]... FILE.msgs[.gz]...
// --set changes a WorldModelConfig field (the ball filter's: world_model_replay.hpp).
// Transcript lines: "# version V gaussian G comm C goalie K", "< datagram received", "> datagram sent".

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "unison/app/world_model_replay.hpp"

int main(int argc, char** argv) {
  std::string out;
  std::vector<std::string> files;
  std::vector<std::pair<std::string, double>> sets;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--set" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      unison::WorldModelConfig probe;
      double v = 0.0;
      try {
        v = eq == std::string::npos ? 0.0 : std::stod(kv.substr(eq + 1));
      } catch (const std::exception&) {
        v = 0.0;
      }
      if (eq == std::string::npos || !unison::set_world_model_field(probe, kv.substr(0, eq), v)) {
        std::fprintf(stderr, "unison-wmreplay: --set %s: unknown field or no value\n", kv.c_str());
        return 2;
      }
      sets.emplace_back(kv.substr(0, eq), v);
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: unison-wmreplay --out DIR [--set NAME=VALUE]... FILE.msgs[.gz]...\n");
      return 0;
    } else {
      files.push_back(a);
    }
  }
  if (out.empty() || files.empty()) {
    std::fprintf(stderr, "usage: unison-wmreplay --out DIR FILE.msgs[.gz]...\n");
    return 2;
  }
  std::filesystem::create_directories(out);
  int failed = 0;
  for (const auto& f : files) {
    const auto r = unison::replay_world_model(f, out, sets);
    if (!r) {
      std::fprintf(stderr, "unison-wmreplay: %s\n", r.error().to_string().c_str());
      ++failed;
    } else {
      std::printf("%s: %d records\n", f.c_str(), *r);
    }
  }
  return failed ? 1 : 0;
}
