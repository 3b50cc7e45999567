// One player's full cycle on the real transcript (fixtures/transcripts/player.txt.gz): parse the
// cycle's datagrams, update the world model, decide and serialize the commands; Arg 0 the default
// strategy, Arg 1 the paper's (learning/models: the mental simulation of the 10 teammates, the
// team assignment; the transcript's says are helios-base's, so no teammate's claim is heard).
// Reports mean and, as counters, wall and thread-CPU p50/p99 [us] (goal p99 <= 2 ms).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <string>
#include <vector>

#include "unison/app/player_client.hpp"
#include "unison/logio/text_file.hpp"

namespace {

using namespace unison;

/// The transcript's server datagrams grouped into cycles, each ending with (think).
std::vector<std::vector<std::string>> cycles() {
  std::vector<std::vector<std::string>> out(1);
  auto r =
      logio::LineReader::open(std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/transcripts/player.txt.gz");
  if (!r) return {};
  while (auto l = r->next()) {
    if (l->rfind("S> ", 0) != 0) continue;
    const auto close = l->find("] ");
    if (close == std::string_view::npos) continue;
    out.back().emplace_back(l->substr(close + 2));
    if (out.back().back() == "(think)") out.emplace_back();
  }
  return out;
}

void BM_PlayerCycle(benchmark::State& state) {
  static const auto cyc = cycles();
  static const auto formations = load_formation_set(std::string(UNISON_SOURCE_DIR) + "/formations");
  if (cyc.size() < 10 || !formations) {
    state.SkipWithError("fixtures or formations missing");
    return;
  }
  std::vector<double> us, cpu;  // wall and thread CPU time per cycle [us]
  std::unique_ptr<WorldModel> wm;
  std::unique_ptr<Brain> brain;
  std::size_t i = cyc.size();
  for (auto _ : state) {
    if (i >= cyc.size()) {
      state.PauseTiming();
      wm = std::make_unique<WorldModel>();
      wm->set_team_name("HELIOS_A");
      const bool paper = state.range(0) == 1;
      brain = std::make_unique<Brain>(*formations, paper ? Strategy::Paper : Strategy::Default);
      if (paper) {
        auto c = make_coordinator(*formations, std::string(UNISON_SOURCE_DIR) + "/learning/models");
        if (!c) {
          state.SkipWithError("learning/models missing");
          return;
        }
        brain->set_coordinator(std::move(*c));
      }
      i = 0;
      state.ResumeTiming();
    }
    const auto t0 = std::chrono::steady_clock::now();
    timespec c0{}, c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    for (const auto& d : cyc[i]) {
      auto m = protocol::parse_server_message(d, 18);
      if (m) wm->update(*m);
    }
    const Decision dec = brain->decide(*wm);
    const std::string text = protocol::to_string(PlayerClient::commands_of(dec, true));
    wm->on_commands_sent(dec.body, dec.neck);
    benchmark::DoNotOptimize(text);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    cpu.push_back((c1.tv_sec - c0.tv_sec) * 1e6 + (c1.tv_nsec - c0.tv_nsec) / 1e3);
    ++i;
  }
  std::sort(us.begin(), us.end());
  if (!us.empty()) {
    state.counters["p50_us"] = us[us.size() / 2];
    state.counters["p99_us"] = us[std::min(us.size() - 1, us.size() * 99 / 100)];
    state.counters["max_us"] = us.back();
    std::sort(cpu.begin(), cpu.end());
    state.counters["cpu_p50_us"] = cpu[cpu.size() / 2];
    state.counters["cpu_p99_us"] = cpu[std::min(cpu.size() - 1, cpu.size() * 99 / 100)];
  }
}
BENCHMARK(BM_PlayerCycle)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->Iterations(3000);

}  // namespace

BENCHMARK_MAIN();
