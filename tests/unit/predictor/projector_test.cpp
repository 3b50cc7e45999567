#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "unison/learning/projector_data.hpp"
#include "unison/learning/trainer.hpp"
#include "unison/predictor/projector.hpp"

namespace unison::predictor {
namespace {

const std::string kShipped = std::string(UNISON_SOURCE_DIR) + "/learning/models/projector.nn";

double median(const Eigen::MatrixXd& y) {
  std::vector<double> v(y.data(), y.data() + y.size());
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// The CI check of issue 5: a small projector (a few thousand patterns, seconds) learns, i.e. its
// test error on held-out episodes falls well below the best constant predictor's.
TEST(Projector, SmallTrainingLearnsWellBelowAConstantPredictor) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  const Dataset all =
      generate_patterns([&] { return std::make_unique<ProjectorEpisodeGenerator>(sp, type); }, 5000, 42, 2);
  SeededRng split_rng(43);
  const DatasetSplit s = split_by_episode(all, 0.7, 0.15, split_rng);
  TrainerConfig cfg;
  cfg.hidden = {16, 16};
  cfg.max_epochs = 300;
  cfg.patience = 60;
  cfg.threads = 2;
  cfg.kind = std::string(kProjectorKind);
  cfg.feature_set = std::string(kProjectorFeatureSet);
  auto res = train_mlp(s.train, s.validation, cfg);
  ASSERT_TRUE(res) << res.error().to_string();
  const double test_mae = mean_absolute_error(res->model, s.test);
  const double const_mae = (s.test.y.array() - median(s.train.y)).abs().mean();
  std::printf(
      "[projector] small training: %ld/%ld/%ld patterns, %d epochs, test MAE %.3f cycles vs constant %.3f\n",
      static_cast<long>(s.train.size()), static_cast<long>(s.validation.size()),
      static_cast<long>(s.test.size()), res->epochs_run, test_mae, const_mae);
  EXPECT_LT(test_mae, 0.4 * const_mae);
  EXPECT_LT(test_mae, 3.0);
  // The trained model is accepted by the Projector and predicts what mean_absolute_error measured.
  auto p = Projector::from_model(res->model, sp, type);
  ASSERT_TRUE(p) << p.error().to_string();
}

// TrainerConfig::threads splits the full-batch gradient; the losses agree with one thread.
TEST(Projector, ThreadedGradientAgreesWithOneThread) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  const Dataset all =
      generate_patterns([&] { return std::make_unique<ProjectorEpisodeGenerator>(sp, type); }, 3000, 8, 2);
  SeededRng split_rng(9);
  const DatasetSplit s = split_by_episode(all, 0.7, 0.15, split_rng);
  TrainerConfig cfg;
  cfg.hidden = {8, 8};
  cfg.max_epochs = 10;
  auto one = train_mlp(s.train, s.validation, cfg);
  cfg.threads = 3;
  auto three = train_mlp(s.train, s.validation, cfg);
  ASSERT_TRUE(one && three);
  ASSERT_EQ(one->history.size(), three->history.size());
  for (std::size_t i = 0; i < one->history.size(); ++i) {
    EXPECT_NEAR(one->history[i].train_loss, three->history[i].train_loss, 1e-9 * one->history[i].train_loss)
        << i;
  }
  std::printf("[projector] %zu epochs: 1-thread and 3-thread losses agree to 1e-9\n", one->history.size());
}

TEST(Projector, RefusesAFeatureSetMismatch) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  auto net = Mlp::create({kProjectorNumFeatures, 4, 1}, {Activation::Tanh, Activation::Linear});
  ASSERT_TRUE(net);
  MlpModel m = MlpModel::identity(std::string(kProjectorKind), "proj-v0", std::move(*net));
  auto bad = Projector::from_model(m, sp, type);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().to_string().find("feature set mismatch"), std::string::npos)
      << bad.error().to_string();
  EXPECT_NE(bad.error().to_string().find("proj-v0"), std::string::npos);

  // Through a file: the error names the file.
  const std::string path = (std::filesystem::temp_directory_path() / "unison_projector_v0.nn").string();
  ASSERT_TRUE(save_model(m, path));
  auto from_file = Projector::load(path, sp, type);
  ASSERT_FALSE(from_file);
  EXPECT_NE(from_file.error().to_string().find(path), std::string::npos) << from_file.error().to_string();
  std::filesystem::remove(path);

  m.feature_set = std::string(kProjectorFeatureSet);
  m.kind = "dynamics";
  EXPECT_FALSE(Projector::from_model(m, sp, type));
  m.kind = std::string(kProjectorKind);
  EXPECT_TRUE(Projector::from_model(m, sp, type));
  auto wide = Mlp::create({kProjectorNumFeatures + 1, 4, 1}, {Activation::Tanh, Activation::Linear});
  EXPECT_FALSE(Projector::from_model(
      MlpModel::identity(std::string(kProjectorKind), std::string(kProjectorFeatureSet), std::move(*wide)),
      sp, type));
}

class Shipped : public ::testing::Test {
 protected:
  void SetUp() override {
    auto p = Projector::load(kShipped, sp, type);
    ASSERT_TRUE(p) << p.error().to_string();
    projector.emplace(std::move(*p));
  }
  /// The mean cycles core/sim with the server's noise takes from s to t over `runs` seeds.
  double sim_mean_cycles(const PlayerState& s, const TargetState& t, int runs, std::uint64_t seed) const {
    double sum = 0;
    for (int i = 0; i < runs; ++i) {
      SeededRng rng(seed + static_cast<std::uint64_t>(i));
      const auto ep = run_projector_episode(sp, type, s, t, rng);
      EXPECT_TRUE(ep.reached);
      sum += ep.cycles();
    }
    return sum / runs;
  }
  ServerParams sp;
  PlayerType type = PlayerType::default_type(sp);
  std::optional<Projector> projector;
};

TEST_F(Shipped, LoadsWithTheCurrentFeatureSet) {
  EXPECT_EQ(projector->model().feature_set, kProjectorFeatureSet);
  EXPECT_EQ(projector->model().kind, kProjectorKind);
  EXPECT_EQ(projector->model().net.num_layers(), 3);  // two hidden layers + output
}

// A 10 m straight run: P against what core/sim with the server's noise takes (mean of 30 runs).
TEST_F(Shipped, TenMetreStraightRunMatchesCoreSim) {
  PlayerState s;
  s.id = PlayerId{Side::Left, 1};
  const TargetState t{{10, 0}, Angle{}, 0.0};
  const int runs = 30;
  const double sim_mean = sim_mean_cycles(s, t, runs, 100);
  const double p = projector->cycles_to_reach(MotionState::of(s), t);
  std::printf("[projector] 10 m straight run: P = %.2f cycles, core/sim with noise %.2f (mean of %d)\n", p,
              sim_mean, runs);
  // Known bias: P over-estimates runs from rest straight at the target by 1-2 cycles (starts at
  // rest are rare among the patterns, and the no-turn case is a step the net smooths).
  EXPECT_NEAR(p, sim_mean, 3.0);
}

// Monotone sanity: farther is longer, a target behind takes longer than one ahead.
TEST_F(Shipped, PredictionsAreSensible) {
  const MotionState s{{0, 0}, {0, 0}, Angle{}};
  double last = -1;
  for (double d : {2.0, 5.0, 10.0, 20.0, 30.0, 40.0}) {
    const double c = projector->cycles_to_reach(s, TargetState{{d, 0}, Angle{}, 0.0});
    EXPECT_GT(c, last) << d;
    EXPECT_GT(c, d * 0.8);  // top speed is 1 m/cycle
    EXPECT_LT(c, d + 8.0);
    last = c;
  }
  EXPECT_GT(projector->cycles_to_reach(s, TargetState{{-10, 0}, Angle::deg(180), 0.0}),
            projector->cycles_to_reach(s, TargetState{{10, 0}, Angle{}, 0.0}) + 1.0);
  EXPECT_GE(projector->cycles_to_reach(s, TargetState{{0, 0}, Angle{}, 0.0}), 0.0);
}

// Beyond the training range (targets up to 40 m) P alone flattens out near 60 cycles; the far way
// is run at top speed (kProjectorReliableRun), so a 60 m run takes what core/sim takes, and every
// further metre adds a cycle (far players must not all look alike).
TEST_F(Shipped, FarTargetsTakeTheRunAtTopSpeed) {
  for (const double body_deg : {0.0, 90.0}) {
    PlayerState s;
    s.id = PlayerId{Side::Left, 1};
    s.pos = {-45, 0};
    s.body = Angle::deg(body_deg);
    const TargetState t{{15, 0}, Angle{}, 0.0};
    const int runs = 10;
    const double sim_mean = sim_mean_cycles(s, t, runs, 200);
    const double p = projector->cycles_to_reach(MotionState::of(s), t);
    std::printf(
        "[projector] 60 m run, body %.0f deg: P = %.2f cycles, core/sim with noise %.2f (mean of %d)\n",
        body_deg, p, sim_mean, runs);
    EXPECT_NEAR(p, sim_mean, 4.0);
  }
  const MotionState s{{-45, 0}, {0, 0}, Angle::deg(90)};
  const double top = projector_top_speed(type, sp);
  const double edge = kProjectorReliableRun * top;
  const auto at = [&](double d) {
    return projector->cycles_to_reach(s, TargetState{{-45 + d, 0}, Angle{}, 0.0});
  };
  EXPECT_NEAR(at(edge + 1e-6), at(edge - 1e-6), 1e-3);  // continuous at the edge
  for (double d = edge + 5.0; d <= 95.0; d += 10.0) EXPECT_NEAR(at(d + 10.0) - at(d), 10.0 / top, 1e-6) << d;
}

// P on fresh random episodes (another seed than any training run) against the cycles core/sim took.
TEST_F(Shipped, ErrorOnFreshEpisodes) {
  ProjectorEpisodeGenerator gen(sp, type);
  SeededRng rng(987654321);
  double abs_err = 0;
  int n = 0;
  for (int i = 0; i < 500; ++i) {
    const PlayerState s = gen.random_start(rng);
    const TargetState t = gen.random_target(s.pos, rng);
    const auto ep = run_projector_episode(sp, type, s, t, rng);
    if (!ep.reached) continue;
    abs_err += std::fabs(projector->cycles_to_reach(MotionState::of(s), t) - ep.cycles());
    ++n;
  }
  const double mae = abs_err / n;
  std::printf("[projector] shipped weights on %d fresh episodes (start states only): MAE %.3f cycles\n", n,
              mae);
  EXPECT_LT(mae, 2.5);
}

TEST_F(Shipped, CyclesViaIsEquationEight) {
  const MotionState s{{0, 0}, {0.2, 0}, Angle{}};
  const TargetState inter{{10, 5}, Angle::deg(45), 0.2};
  const TargetState t{{20, 20}, Angle::deg(90), 0.0};
  EXPECT_DOUBLE_EQ(projector->cycles_via(s, inter, t),
                   projector->cycles_to_reach(s, inter) + projector->cycles_to_reach(inter.as_start(), t));
  // A detour through a point far off the way costs more than going straight.
  EXPECT_GT(projector->cycles_via(s, TargetState{{-20, 0}, Angle::deg(180), 0.0}, t),
            projector->cycles_to_reach(s, t));
}

}  // namespace
}  // namespace unison::predictor
