// core/protocol: parsing and serializing the two messages every player gets every cycle, taken
// from the real transcript (fixtures/rcssserver-19/transcripts/player.txt.gz).
// Goals: parse see <= 2 us, parse sense_body <= 0.5 us.

#include <benchmark/benchmark.h>
#include <zlib.h>

#include <string>

#include "unison/protocol/client_messages.hpp"
#include "unison/protocol/server_messages.hpp"

namespace {

using namespace unison::protocol;

// The longest "(see" and the first "(sense_body" datagram of the player transcript.
std::string find_datagram(const char* head, bool longest) {
  const std::string path = std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/transcripts/player.txt.gz";
  gzFile g = gzopen(path.c_str(), "rb");
  std::string best;
  if (g == nullptr) return best;
  static char buf[65536];
  while (gzgets(g, buf, sizeof buf) != nullptr) {
    std::string line = buf;
    if (line.rfind("S> ", 0) != 0) continue;
    const std::size_t at = line.find("] (");
    if (at == std::string::npos || line.compare(at + 2, std::char_traits<char>::length(head), head) != 0) continue;
    std::string dg = line.substr(at + 2);
    while (!dg.empty() && dg.back() == '\n') dg.pop_back();
    if (!longest) {
      best = dg;
      break;
    }
    if (dg.size() > best.size()) best = dg;
  }
  gzclose(g);
  return best;
}

void BM_ParseSee(benchmark::State& state) {
  const std::string text = find_datagram("(see ", true);
  for (auto _ : state) {
    auto m = parse_see(text);
    benchmark::DoNotOptimize(m);
  }
  state.SetLabel(std::to_string(text.size()) + " bytes, " + std::to_string(parse_see(text)->objects.size()) + " objects");
}
BENCHMARK(BM_ParseSee);

void BM_ParseSeeTypical(benchmark::State& state) {
  const std::string text = find_datagram("(see ", false);
  for (auto _ : state) {
    auto m = parse_see(text);
    benchmark::DoNotOptimize(m);
  }
  state.SetLabel(std::to_string(text.size()) + " bytes, " + std::to_string(parse_see(text)->objects.size()) + " objects");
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

}  // namespace

BENCHMARK_MAIN();
