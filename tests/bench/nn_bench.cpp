// core/nn and learning/ timings: single-sample inference of the projector-sized net, and one
// full-batch iRprop+ epoch on the paper's data-set size (300,000 patterns x 10 features).
#include <benchmark/benchmark.h>

#include <cmath>

#include "unison/learning/rprop.hpp"
#include "unison/nn/model.hpp"

namespace unison {
namespace {

Mlp projector_net(std::uint64_t seed) {
  auto m = Mlp::create({10, 32, 32, 1}, {Activation::Tanh, Activation::Tanh, Activation::Linear});
  SeededRng rng(seed);
  m->init_random(rng);
  return std::move(*m);
}

void BM_MlpForwardSingle_10_32_32_1(benchmark::State& state) {
  const Mlp net = projector_net(1);
  Mlp::Scratch s = net.make_scratch();
  SeededRng rng(2);
  double x[10];
  for (double& v : x) v = rng.uniform(-1, 1);
  double y = 0.0;
  for (auto _ : state) {
    x[0] += 1e-9;  // keep the input changing so nothing is hoisted
    net.forward(x, std::span<double>(&y, 1), s);
    benchmark::DoNotOptimize(y);
  }
}
BENCHMARK(BM_MlpForwardSingle_10_32_32_1);

void BM_MlpModelPredictSingle_10_32_32_1(benchmark::State& state) {
  const MlpModel m = MlpModel::identity("projector", "bench", projector_net(1));
  Mlp::Scratch s = m.net.make_scratch();
  double x[10] = {0.1, 0.2, 0.3, 0.4, 0.5, -0.1, -0.2, -0.3, -0.4, -0.5};
  double y = 0.0;
  for (auto _ : state) {
    x[0] += 1e-9;
    m.predict(x, std::span<double>(&y, 1), s);
    benchmark::DoNotOptimize(y);
  }
}
BENCHMARK(BM_MlpModelPredictSingle_10_32_32_1);

void BM_RpropEpoch_300k_x_10(benchmark::State& state) {
  const Eigen::Index n = 300000;
  Mlp net = projector_net(3);
  SeededRng rng(4);
  Eigen::MatrixXd x(10, n), y(1, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (int i = 0; i < 10; ++i) x(i, j) = rng.uniform(-1.5, 1.5);
    y(0, j) = std::sin(x(0, j)) * x(1, j) + 0.1 * x(2, j);
  }
  Mlp::BatchScratch scratch = net.make_batch_scratch(state.range(0));
  IRpropPlus rprop(net.num_parameters(), RpropParams{});
  Eigen::VectorXd grad;
  for (auto _ : state) {
    const double loss = net.loss_and_gradient(x, y, grad, scratch);
    rprop.step(net.parameters(), grad, loss);
    benchmark::DoNotOptimize(loss);
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_RpropEpoch_300k_x_10)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace unison

BENCHMARK_MAIN();
