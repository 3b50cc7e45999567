// agent/coordination: one full team decision incl. the mental simulation of all 10 teammates
// (goal <= 1 ms), one assignment (eq. 3), the optimal one (eq. 1), and projector inference.
#include <benchmark/benchmark.h>

#include <random>
#include <string>

#include "unison/coordination/coordinator.hpp"

namespace {
using namespace unison;
using namespace unison::coordination;

struct Fixture {
  ServerParams sp{};
  std::vector<PlayerType> types{PlayerType{}};
  FormationSet formations = *load_formation_set(std::string(UNISON_SOURCE_DIR) + "/formations");
  predictor::Projector proj = *predictor::Projector::load(
      std::string(UNISON_SOURCE_DIR) + "/learning/models/projector.nn", ServerParams{}, PlayerType{});
  std::vector<TeamView> situations;

  Fixture() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> x(-45.0, 45.0), y(-30.0, 30.0), b(-180.0, 180.0), v(-1.5, 1.5);
    for (int s = 0; s < 16; ++s) {
      TeamView tv;
      tv.viewer = 7;
      tv.mode = PlayMode::PlayOn;
      tv.ball_known = true;
      tv.ball = BallState{{x(rng), y(rng)}, {v(rng), v(rng)}, {}};
      if (s % 4 == 0) tv.ball.vel = {};
      tv.ball_sigma = 0.2;
      for (Unum u = 1; u <= 11; ++u) {
        Mate m;
        m.unum = u;
        m.goalie = u == 1;
        m.state.pos = u == 1 ? Vec2{-49.0, 0.0} : Vec2{x(rng), y(rng)};
        m.state.body = Angle::deg(b(rng));
        tv.mates.push_back(m);
      }
      if (s % 4 == 0) tv.ball.pos = tv.mates[5].state.pos + Vec2{0.4, 0.0};  // 6 holds the ball
      for (int i = 0; i < 11; ++i) tv.opps.push_back(Opponent{{x(rng), y(rng)}, {}, i == 0});
      situations.push_back(tv);
    }
  }
};

Fixture& fx() {
  static Fixture f;
  return f;
}

void BM_ProjectorInference(benchmark::State& state) {
  auto& f = fx();
  const predictor::MotionState s{{0.0, 0.0}, {0.2, 0.1}, Angle::deg(30.0)};
  const predictor::TargetState t{{12.0, -7.0}, Angle::deg(-20.0), 0.0};
  for (auto _ : state) benchmark::DoNotOptimize(f.proj.cycles_to_reach(s, t));
}
BENCHMARK(BM_ProjectorInference);

void BM_GreedyAssignment(benchmark::State& state) {
  auto& f = fx();
  std::size_t i = 0;
  long calls = 0;
  for (auto _ : state) {
    const CostModel m(f.proj, sim::SimParams{f.sp, f.types});
    benchmark::DoNotOptimize(
        assign_team(f.situations[i++ % f.situations.size()], m, f.formations, CoordParams{}));
    calls += m.projector_calls();
  }
  state.counters["P_calls"] =
      benchmark::Counter(static_cast<double>(calls), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_GreedyAssignment)->Unit(benchmark::kMicrosecond);

void BM_OptimalAssignment(benchmark::State& state) {
  auto& f = fx();
  CoordParams p;
  p.method = Method::Optimal;
  std::size_t i = 0;
  for (auto _ : state) {
    const CostModel m(f.proj, sim::SimParams{f.sp, f.types});
    benchmark::DoNotOptimize(assign_team(f.situations[i++ % f.situations.size()], m, f.formations, p));
  }
}
BENCHMARK(BM_OptimalAssignment)->Unit(benchmark::kMicrosecond);

/// The whole team decision of one agent: its own assignment plus the simulated assignment of
/// every one of the 10 teammates. arg 0: every teammate's view differs (each said a different
/// ball: all 10 recomputed, the worst case); arg 1: the views equal the own one (no key features
/// newer than the own estimate, the common case).
void BM_TeamDecisionWithMentalSimulation(benchmark::State& state) {
  auto& f = fx();
  const bool all_differ = state.range(0) == 0;
  std::size_t i = 0;
  long calls = 0, views = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const TeamView& own = f.situations[i++ % f.situations.size()];
    std::vector<TeamView> mates;
    for (const auto& m : own.mates) {
      if (m.unum == own.viewer) continue;
      TeamView v = own;
      v.viewer = m.unum;
      if (all_differ) v.ball.pos += Vec2{0.05 * m.unum, -0.03 * m.unum};
      mates.push_back(std::move(v));
    }
    state.ResumeTiming();
    const CostModel m(f.proj, sim::SimParams{f.sp, f.types});
    const auto d = simulate_team(own, mates, m, f.formations, CoordParams{});
    benchmark::DoNotOptimize(d);
    calls += m.projector_calls();
    views += d.views_computed;
  }
  state.counters["P_calls"] =
      benchmark::Counter(static_cast<double>(calls), benchmark::Counter::kAvgIterations);
  state.counters["views"] =
      benchmark::Counter(static_cast<double>(views), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_TeamDecisionWithMentalSimulation)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
