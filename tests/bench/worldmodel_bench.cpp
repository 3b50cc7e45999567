// One self-localization from a typical see of the real server (rcssserver 19, protocol 18,
// normal view): the observer's frames of the golden sensors recording, cycled through.
#include <benchmark/benchmark.h>

#include "../unit/worldmodel/see_fixture.hpp"

namespace {

const std::vector<unison::testing::SeeFrame>& frames() {
  static const auto f = unison::testing::read_frames(std::string(UNISON_FIXTURES_DIR) +
                                                     "/rcssserver-19/golden/sensors/sensors_v18.txt.gz");
  return f;
}

void run(benchmark::State& state, bool seeded) {
  const auto& fs = frames();
  if (fs.empty()) {
    state.SkipWithError("fixture missing");
    return;
  }
  std::size_t i = 0, flags = 0, n = 0, iterations = 0;
  for (auto _ : state) {
    const auto& fr = fs[i++ % fs.size()];
    unison::LocalizationInput in;
    in.flags = fr.flags;
    in.lines = fr.lines;
    in.neck = unison::Angle::deg(fr.neck_deg);
    if (seeded)
      in.seed = unison::PoseSeed{fr.true_pos + unison::Vec2{0.5, -0.3},
                                 unison::Angle::deg(fr.true_body_deg + fr.true_neck_deg + 3), 1.0, 10.0};
    auto r = unison::localize(in);
    if (r) iterations += static_cast<std::size_t>(r->iterations);
    benchmark::DoNotOptimize(r);
    flags += fr.flags.size();
    ++n;
  }
  state.counters["flags_per_see"] = static_cast<double>(flags) / static_cast<double>(n);
  state.counters["iterations"] = static_cast<double>(iterations) / static_cast<double>(n);
}

void BM_LocalizeUnseeded(benchmark::State& s) { run(s, false); }
void BM_LocalizeSeeded(benchmark::State& s) { run(s, true); }
BENCHMARK(BM_LocalizeUnseeded)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LocalizeSeeded)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
