#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "unison/learning/dynamics_data.hpp"
#include "unison/learning/projector_data.hpp"
#include "unison/learning/trainer.hpp"
#include "unison/predictor/dynamics.hpp"
#include "unison/sim/world.hpp"

namespace unison::predictor {
namespace {

TEST(DynamicsFeatures, EncodeTheCommand) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  const MotionState s{{3, 4}, {0, 0.2}, Angle::deg(90)};  // moving along its body
  const auto dash = dynamics_features(s, 0.9, BodyCommand{Dash{50.0, 90.0}}, type, sp);
  EXPECT_NEAR(dash[0], 0.2, 1e-12);
  EXPECT_NEAR(dash[1], 0.0, 1e-12);
  EXPECT_EQ(dash[2], 0.9);
  EXPECT_EQ(dash[3], 1.0);
  EXPECT_NEAR(dash[4], 0.5, 1e-12);
  EXPECT_NEAR(dash[5], 0.0, 1e-12);
  EXPECT_NEAR(dash[6], 1.0, 1e-12);
  EXPECT_EQ(dash[7], 0.0);
  const auto turn = dynamics_features(s, 1.0, BodyCommand{Turn{-90.0}}, type, sp);
  EXPECT_EQ(turn[3], 0.0);
  EXPECT_EQ(turn[7], 1.0);
  EXPECT_NEAR(turn[8], -0.5, 1e-12);
  const auto none = dynamics_features(s, 1.0, std::nullopt, type, sp);
  EXPECT_EQ(none[3], 0.0);
  EXPECT_EQ(none[7], 0.0);
}

TEST(DynamicsFeatures, TargetsRoundTrip) {
  SeededRng rng(4);
  for (int i = 0; i < 200; ++i) {
    const MotionState a{{rng.uniform(-50, 50), rng.uniform(-30, 30)},
                        {rng.uniform(-1, 1), rng.uniform(-1, 1)},
                        Angle::deg(rng.uniform(-180, 180))};
    const MotionState b{a.pos + Vec2{rng.uniform(-1, 1), rng.uniform(-1, 1)},
                        {rng.uniform(-1, 1), rng.uniform(-1, 1)},
                        a.body + Angle::deg(rng.uniform(-170, 170))};
    const MotionState c = apply_dynamics_outputs(a, dynamics_targets(a, b));
    EXPECT_NEAR(c.pos.dist(b.pos), 0.0, 1e-9);
    EXPECT_NEAR(c.vel.dist(b.vel), 0.0, 1e-9);
    EXPECT_NEAR((c.body - b.body).deg(), 0.0, 1e-9);
  }
}

// Δ learned from a few thousand core/sim transitions beats a constant predictor by far.
TEST(Dynamics, SmallTrainingLearns) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  const Dataset all =
      generate_patterns([&] { return std::make_unique<DynamicsEpisodeGenerator>(sp, type); }, 6000, 9, 2);
  SeededRng split_rng(10);
  const DatasetSplit s = split_by_episode(all, 0.7, 0.15, split_rng);
  TrainerConfig cfg;
  cfg.hidden = {16, 16};
  cfg.max_epochs = 300;
  cfg.patience = 60;
  cfg.threads = 2;
  cfg.kind = std::string(kDynamicsKind);
  cfg.feature_set = std::string(kDynamicsFeatureSet);
  auto res = train_mlp(s.train, s.validation, cfg);
  ASSERT_TRUE(res) << res.error().to_string();
  const Eigen::MatrixXd pred = res->model.predict_batch(s.test.x.transpose());
  const Eigen::VectorXd mae = (pred - s.test.y.transpose()).cwiseAbs().rowwise().mean();
  for (int k = 0; k < kDynamicsNumOutputs; ++k) {
    const double mean = s.train.y.col(k).mean();
    const double const_mae = (s.test.y.col(k).array() - mean).abs().mean();
    std::printf("[dynamics] output %d: test MAE %.4f vs constant %.4f\n", k, mae(k), const_mae);
    EXPECT_LT(mae(k), 0.5 * const_mae) << "output " << k;
  }
  auto d = Dynamics::from_model(res->model, sp, type);
  ASSERT_TRUE(d) << d.error().to_string();
}

TEST(Dynamics, RefusesAFeatureSetMismatch) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  auto net =
      Mlp::create({kDynamicsNumFeatures, 4, kDynamicsNumOutputs}, {Activation::Tanh, Activation::Linear});
  MlpModel m = MlpModel::identity(std::string(kDynamicsKind), "dyn-v0", std::move(*net));
  auto bad = Dynamics::from_model(m, sp, type);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().to_string().find("feature set mismatch"), std::string::npos);
  m.feature_set = std::string(kDynamicsFeatureSet);
  EXPECT_TRUE(Dynamics::from_model(m, sp, type));
}

// The shipped Δ against core/sim (noise-free) on a few typical commands.
TEST(Dynamics, ShippedWeightsPredictCoreSim) {
  const ServerParams sp;
  const PlayerType type = PlayerType::default_type(sp);
  const std::string path = std::string(UNISON_SOURCE_DIR) + "/learning/models/dynamics.nn";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not generated (unison-train dynamics)";
  auto d = Dynamics::load(path, sp, type);
  ASSERT_TRUE(d) << d.error().to_string();
  const std::span<const PlayerType> types(&type, 1);
  const sim::SimParams prm{sp, types};
  DynamicsEpisodeGenerator gen(sp, type);
  SeededRng rng(77);
  double pos_err = 0, body_err = 0;
  const int n = 500;
  for (int i = 0; i < n; ++i) {
    sim::WorldState w;
    w.mode = PlayMode::PlayOn;
    w.ball.pos = {0, 1000};
    PlayerState p;
    p.id = PlayerId{Side::Left, 1};
    p.body = Angle::deg(rng.uniform(-180, 180));
    p.vel = Vec2::polar(rng.uniform(0, 0.4), Angle::deg(rng.uniform(-180, 180)));
    w.players.push_back(p);
    const auto cmd = gen.random_command(rng);
    ZeroNoiseRng zero;
    if (cmd) sim::apply_command(w, 0, *cmd, prm, zero);
    sim::advance(w, prm, zero);
    const MotionState pred = d->predict(MotionState::of(p), p.effort, cmd);
    pos_err += pred.pos.dist(w.players[0].pos);
    body_err += std::fabs((pred.body - w.players[0].body).deg());
  }
  std::printf(
      "[dynamics] shipped weights vs noise-free core/sim, %d random commands: position error %.3f m, "
      "body error %.2f deg (mean)\n",
      n, pos_err / n, body_err / n);
  EXPECT_LT(pos_err / n, 0.1);
  EXPECT_LT(body_err / n, 5.0);
}

}  // namespace
}  // namespace unison::predictor
