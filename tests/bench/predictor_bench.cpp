// agent/predictor + learning timings: projector inference (goal <= 5 us), eq. 8 through one
// intermediate state, the feature function alone, and generating projector training patterns in
// core/sim. The training time for 300k patterns on 2 cores (goal <= 5 min) is printed by
// `unison-train projector --patterns 300000 --seed 1 --threads 2` (learning/README.md).
#include <benchmark/benchmark.h>

#include <string>

#include "unison/learning/projector_data.hpp"
#include "unison/predictor/projector.hpp"

namespace unison::predictor {
namespace {

// The shipped weights; a random network of the same shape if the file is missing (same cost).
Projector load_projector(const ServerParams& sp, const PlayerType& type) {
  if (auto p = Projector::load(std::string(UNISON_SOURCE_DIR) + "/learning/models/projector.nn", sp, type)) {
    return std::move(*p);
  }
  auto net = Mlp::create({kProjectorNumFeatures, 32, 32, 1},
                         {Activation::Tanh, Activation::Tanh, Activation::Linear});
  SeededRng rng(1);
  net->init_random(rng);
  return std::move(*Projector::from_model(
      MlpModel::identity(std::string(kProjectorKind), std::string(kProjectorFeatureSet), std::move(*net)), sp,
      type));
}

void BM_ProjectorCyclesToReach(benchmark::State& state) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  const Projector p = load_projector(sp, type);
  MotionState s{{-10, 5}, {0.2, 0.1}, Angle::deg(30)};
  const TargetState t{{12, -8}, Angle::deg(-60), 0.2};
  for (auto _ : state) {
    s.pos.x += 1e-9;  // keep the input changing so nothing is hoisted
    benchmark::DoNotOptimize(p.cycles_to_reach(s, t));
  }
}
BENCHMARK(BM_ProjectorCyclesToReach);

void BM_ProjectorCyclesVia(benchmark::State& state) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  const Projector p = load_projector(sp, type);
  MotionState s{{-10, 5}, {0.2, 0.1}, Angle::deg(30)};
  const TargetState i{{0, 0}, Angle::deg(0), 0.3};
  const TargetState t{{12, -8}, Angle::deg(-60), 0.0};
  for (auto _ : state) {
    s.pos.x += 1e-9;
    benchmark::DoNotOptimize(p.cycles_via(s, i, t));
  }
}
BENCHMARK(BM_ProjectorCyclesVia);

void BM_ProjectorFeatures(benchmark::State& state) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  MotionState s{{-10, 5}, {0.2, 0.1}, Angle::deg(30)};
  const TargetState t{{12, -8}, Angle::deg(-60), 0.2};
  for (auto _ : state) {
    s.pos.x += 1e-9;
    benchmark::DoNotOptimize(projector_features(s, t, type, sp));
  }
}
BENCHMARK(BM_ProjectorFeatures);

// Patterns per second of the core/sim episode generator (one thread).
void BM_ProjectorEpisodeGeneration(benchmark::State& state) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  ProjectorEpisodeGenerator gen(sp, type);
  SeededRng rng(1);
  std::int64_t id = 0, patterns = 0;
  for (auto _ : state) {
    DatasetBuilder b(gen.num_inputs(), gen.num_outputs());
    gen.generate_episode(id++, rng, b);
    patterns += b.size();
  }
  state.counters["patterns/s"] =
      benchmark::Counter(static_cast<double>(patterns), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ProjectorEpisodeGeneration);

}  // namespace
}  // namespace unison::predictor
BENCHMARK_MAIN();
