// core/sim benchmark: one whole cycle (commands + step) of 22 players and the ball, with noise.
// Target (issue 2): <= 20 us per step.

#include <benchmark/benchmark.h>

#include <vector>

#include "unison/sim/world.hpp"

namespace {

using namespace unison;
using namespace unison::sim;

WorldState kickoff_world() {
  WorldState w;
  w.mode = PlayMode::PlayOn;
  for (int i = 0; i < 22; ++i) {
    PlayerState p;
    p.id = {i < 11 ? Side::Left : Side::Right, i % 11 + 1};
    // A crowded midfield so that collisions are actually checked and sometimes resolved.
    p.pos = {-10.0 + (i % 11) * 2.0, (i / 11) * 1.0 - 0.5};
    p.body = Angle::deg(i * 33.0);
    w.players.push_back(p);
  }
  w.ball.pos = {0.0, 0.0};
  return w;
}

void BM_StepTwentyTwoPlayers(benchmark::State& state) {
  const ServerParams sp;  // default rcssserver noise on
  std::vector<PlayerType> types{PlayerType::default_type(sp)};
  const SimParams prm{sp, types};
  SeededRng rng(1);
  WorldState w = kickoff_world();
  std::vector<PlayerCommands> cmds(22);
  int t = 0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < 22; ++i) {
      cmds[i].player = i;
      cmds[i].turn_neck = TurnNeck{5.0};
      if ((t + i) % 9 == 0) {
        cmds[i].body = BodyCommand{Turn{40.0}};
      } else if ((t + i) % 13 == 0) {
        cmds[i].body = BodyCommand{Kick{80.0, 10.0}};
      } else {
        cmds[i].body = BodyCommand{Dash{100.0, static_cast<double>((i % 4) * 45), {}, {}}};
      }
    }
    step(w, cmds, prm, rng);
    if (++t % 200 == 0) w = kickoff_world();  // keep the players together
    benchmark::DoNotOptimize(w.ball.pos);
  }
}
BENCHMARK(BM_StepTwentyTwoPlayers);

void BM_AdvanceOnly(benchmark::State& state) {
  const ServerParams sp;
  std::vector<PlayerType> types{PlayerType::default_type(sp)};
  const SimParams prm{sp, types};
  SeededRng rng(2);
  WorldState w = kickoff_world();
  int t = 0;
  for (auto _ : state) {
    advance(w, prm, rng);
    if (++t % 200 == 0) w = kickoff_world();
    benchmark::DoNotOptimize(w.players.data());
  }
}
BENCHMARK(BM_AdvanceOnly);

}  // namespace

BENCHMARK_MAIN();
