// core/logio: reading a full real match log (rcssserver 19, HELIOS_A vs HELIOS_B, 6619 shows,
// 4.8 MB gzip / ~22 MB text) and the per-show parse/serialize costs.
#include <benchmark/benchmark.h>

#include <string>

#include "unison/logio/rcg.hpp"

namespace {

const std::string kHelios =
    std::string(UNISON_FIXTURES_DIR) + "/rcssserver-19/logs/20261213053638-HELIOS_A_2-vs-HELIOS_B_2.rcg.gz";

struct Count : unison::logio::RcgVisitor {
  std::size_t players = 0;
  void on_show(const unison::protocol::ShowRecord& s, std::size_t) override { players += s.players.size(); }
};

/// The first show line of the HELIOS log.
std::string first_show() {
  auto r = unison::logio::LineReader::open(kHelios);
  if (!r) return {};
  while (auto l = r->next())
    if (l->substr(0, 6) == "(show ") return std::string(*l);
  return {};
}

void BM_ReadHeliosRcg(benchmark::State& state) {
  for (auto _ : state) {
    Count c;
    auto sum = unison::logio::read_rcg(kHelios, c);
    if (!sum) {
      state.SkipWithError(sum.error().to_string().c_str());
      return;
    }
    benchmark::DoNotOptimize(c.players);
    state.counters["shows"] = static_cast<double>(sum->shows);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * 6619);
}
BENCHMARK(BM_ReadHeliosRcg)->Unit(benchmark::kMillisecond);

void BM_ReadHeliosLinesOnly(benchmark::State& state) {
  for (auto _ : state) {
    auto r = unison::logio::LineReader::open(kHelios);
    std::size_t n = 0;
    while (auto l = r->next()) n += l->size();
    benchmark::DoNotOptimize(n);
    state.SetBytesProcessed(static_cast<std::int64_t>(r->bytes()));
  }
}
BENCHMARK(BM_ReadHeliosLinesOnly)->Unit(benchmark::kMillisecond);

void BM_ParseShow(benchmark::State& state) {
  const std::string text = first_show();
  for (auto _ : state) {
    auto s = unison::protocol::parse_show(text);
    benchmark::DoNotOptimize(s);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text.size()));
}
BENCHMARK(BM_ParseShow);

void BM_SerializeShow(benchmark::State& state) {
  auto s = unison::protocol::parse_show(first_show());
  std::string out;
  for (auto _ : state) {
    out.clear();
    unison::protocol::append_show(out, *s, unison::protocol::ShowFormat{5, false});
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_SerializeShow);

}  // namespace

BENCHMARK_MAIN();
