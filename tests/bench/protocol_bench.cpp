// core/protocol: parsing and serializing the two messages every player gets every cycle, taken
// from the real transcript (fixtures/rcssserver-19/transcripts/player.txt.gz).
// Goals: parse see <= 2 us, parse sense_body <= 0.5 us. Also the monitor (show ...) of the HELIOS
// game log, which the server serializes every cycle.
//
// `protocol_bench --fixed-loop N` runs every case exactly N times without Google Benchmark, for
// load-independent instruction counts:
//   valgrind --tool=callgrind --toggle-collect='*run_case*' bench/protocol_bench --fixed-loop 1000
//   callgrind_annotate --inclusive=yes callgrind.out.* | grep run_case   (divide by N)
// Cases: 0 longest see, 1 typical see, 2 sense_body, 3 serialize see, 4 parse show, 5 serialize show.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "../unit/protocol/fixture_lines.hpp"
#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/monitor.hpp"
#include "unison/protocol/server_messages.hpp"

namespace {

using namespace unison::protocol;

// The longest "(see" and the first "(sense_body" datagram of the player transcript.
std::string find_datagram(const char* head, bool longest) {
  const std::string path = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/transcripts/player.txt.gz";
  std::string best;
  unison::protocol::testing::for_each_line(path, [&](const std::string& line) {
    if (!longest && !best.empty()) return;
    if (line.rfind("S> ", 0) != 0) return;
    const std::size_t at = line.find("] (");
    if (at == std::string::npos || line.compare(at + 2, std::char_traits<char>::length(head), head) != 0)
      return;
    if (!longest || line.size() - (at + 2) > best.size()) best = line.substr(at + 2);
  });
  return best;
}

// The first (show ...) line of the HELIOS game log (a game-log show: no (pm)/(tm)).
std::string first_show() {
  const std::string path =
      std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz";
  std::string show;
  unison::protocol::testing::for_each_line(path, [&](const std::string& line) {
    if (show.empty() && line.rfind("(show ", 0) == 0) show = line;
  });
  return show;
}

void BM_ParseSee(benchmark::State& state) {
  const std::string text = find_datagram("(see ", true);
  for (auto _ : state) {
    auto m = parse_see(text);
    benchmark::DoNotOptimize(m);
  }
  state.SetLabel(std::to_string(text.size()) + " bytes, " + std::to_string(parse_see(text)->objects.size()) +
                 " objects");
}
BENCHMARK(BM_ParseSee);

void BM_ParseSeeTypical(benchmark::State& state) {
  const std::string text = find_datagram("(see ", false);
  for (auto _ : state) {
    auto m = parse_see(text);
    benchmark::DoNotOptimize(m);
  }
  state.SetLabel(std::to_string(text.size()) + " bytes, " + std::to_string(parse_see(text)->objects.size()) +
                 " objects");
}
BENCHMARK(BM_ParseSeeTypical);

void BM_ParseSenseBody(benchmark::State& state) {
  const std::string text = find_datagram("(sense_body ", false);
  for (auto _ : state) {
    auto m = parse_sense_body(text);
    benchmark::DoNotOptimize(m);
  }
  state.SetLabel(std::to_string(text.size()) + " bytes");
}
BENCHMARK(BM_ParseSenseBody);

void BM_SerializeSee(benchmark::State& state) {
  const See see = *parse_see(find_datagram("(see ", true));
  std::string out;
  for (auto _ : state) {
    out.clear();
    append(out, see);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_SerializeSee);

void BM_SerializeSenseBody(benchmark::State& state) {
  const SenseBody sb = *parse_sense_body(find_datagram("(sense_body ", false));
  std::string out;
  for (auto _ : state) {
    out.clear();
    append(out, sb);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_SerializeSenseBody);

void BM_ParsePlayerCommands(benchmark::State& state) {
  const std::string text = "(kick 100 -83.6192)(turn_neck 110)(attentionto our 2)(done)";
  for (auto _ : state) {
    auto m = parse_player_commands(text);
    benchmark::DoNotOptimize(m);
  }
}
BENCHMARK(BM_ParsePlayerCommands);

void BM_ParseShow(benchmark::State& state) {
  const std::string text = first_show();
  for (auto _ : state) {
    auto s = parse_show(text);
    benchmark::DoNotOptimize(s);
  }
  state.SetLabel(std::to_string(text.size()) + " bytes, " + std::to_string(parse_show(text)->players.size()) +
                 " players");
}
BENCHMARK(BM_ParseShow);

void BM_SerializeShow(benchmark::State& state) {
  const ShowRecord show = *parse_show(first_show());
  std::string out;
  for (auto _ : state) {
    out.clear();
    append_show(out, show);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_SerializeShow);

// One case of the fixed loop: a distinct, not inlined function per case (run_case<K>), so that
// callgrind attributes each case's instructions to its own symbol.
template <int K, typename F>
[[gnu::noinline]] void run_case(const F& body, long n) {
  for (long i = 0; i < n; ++i) body();
}

int fixed_loop(long n) {
  const std::string see = find_datagram("(see ", true);
  const std::string see_typical = find_datagram("(see ", false);
  const std::string sense = find_datagram("(sense_body ", false);
  const std::string show_text = first_show();
  const See see_msg = *parse_see(see);
  const ShowRecord show = *parse_show(show_text);
  std::string out;
  std::size_t sink = 0;
  run_case<0>([&] { sink += parse_see(see)->objects.size(); }, n);
  run_case<1>([&] { sink += parse_see(see_typical)->objects.size(); }, n);
  run_case<2>([&] { sink += static_cast<std::size_t>(parse_sense_body(sense)->time); }, n);
  run_case<3>([&] { out.clear(), append(out, see_msg), sink += out.size(); }, n);
  run_case<4>([&] { sink += parse_show(show_text)->players.size(); }, n);
  run_case<5>([&] { out.clear(), append_show(out, show), sink += out.size(); }, n);
  std::printf("fixed loop: 6 cases x %ld iterations (checksum %zu)\n", n, sink);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--fixed-loop") == 0) return fixed_loop(std::atol(argv[2]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
