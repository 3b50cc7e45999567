#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>

#include "unison/learning/trainer.hpp"

namespace unison {
namespace {

// A toy episode generator standing in for the core/sim one: each episode draws a "situation"
// offset and emits several correlated patterns of y = sin(x1) * x2 (+ optional noise).
class SinProductGenerator final : public EpisodeGenerator {
 public:
  SinProductGenerator(int per_episode, double noise) : per_episode_(per_episode), noise_(noise) {}
  int num_inputs() const override { return 2; }
  int num_outputs() const override { return 1; }
  void generate_episode(std::int64_t id, Rng& rng, DatasetBuilder& out) override {
    const double cx = rng.uniform(-2.5, 2.5), cy = rng.uniform(-1.5, 1.5);
    for (int k = 0; k < per_episode_; ++k) {
      const double x[2] = {cx + rng.uniform(-0.5, 0.5), cy + rng.uniform(-0.5, 0.5)};
      const double y = std::sin(x[0]) * x[1] + (noise_ > 0 ? rng.normal(0.0, noise_) : 0.0);
      out.add(id, x, std::span<const double>(&y, 1));
    }
  }

 private:
  int per_episode_;
  double noise_;
};

double constant_predictor_mae(const Dataset& train, const Dataset& test) {
  // The best constant for MAE is the median of the training outputs.
  std::vector<double> ys(train.y.data(), train.y.data() + train.size());
  std::nth_element(ys.begin(), ys.begin() + static_cast<long>(ys.size() / 2), ys.end());
  const double med = ys[ys.size() / 2];
  return (test.y.array() - med).abs().mean();
}

TEST(Dataset, SplitByEpisodeNeverSharesAnEpisode) {
  SinProductGenerator gen(7, 0.0);
  SeededRng rng(1);
  const Dataset d = generate_dataset(gen, 200, rng);
  ASSERT_EQ(d.size(), 1400);
  ASSERT_TRUE(d.validate().has_value());
  SeededRng split_rng(2);
  const DatasetSplit s = split_by_episode(d, 0.7, 0.15, split_rng);
  EXPECT_EQ(s.train.size() + s.validation.size() + s.test.size(), d.size());
  std::set<std::int64_t> tr(s.train.episode.begin(), s.train.episode.end());
  std::set<std::int64_t> va(s.validation.episode.begin(), s.validation.episode.end());
  std::set<std::int64_t> te(s.test.episode.begin(), s.test.episode.end());
  EXPECT_EQ(tr.size(), 140u);
  EXPECT_EQ(va.size(), 30u);
  EXPECT_EQ(te.size(), 30u);
  for (auto e : va) EXPECT_FALSE(tr.count(e));
  for (auto e : te) EXPECT_FALSE(tr.count(e) || va.count(e));
  // Rows moved with their episode: pattern values still belong to their episode's function.
  for (Eigen::Index i = 0; i < s.test.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.test.y(i, 0), std::sin(s.test.x(i, 0)) * s.test.x(i, 1));
  }
  // Same seed, same split.
  SeededRng again(2);
  EXPECT_EQ(split_by_episode(d, 0.7, 0.15, again).test.episode, s.test.episode);
}

TEST(Trainer, IRpropLearnsSinTimesX) {
  SinProductGenerator gen(10, 0.0);
  SeededRng rng(3);
  const Dataset d = generate_dataset(gen, 600, rng);
  SeededRng split_rng(4);
  const DatasetSplit s = split_by_episode(d, 0.7, 0.15, split_rng);
  TrainerConfig cfg;
  cfg.hidden = {16, 16};
  cfg.max_epochs = 600;
  cfg.patience = 100;
  cfg.kind = "toy";
  cfg.feature_set = "sinx-v1";
  auto r = train_mlp(s.train, s.validation, cfg);
  ASSERT_TRUE(r.has_value()) << r.error().to_string();
  const double test_mae = mean_absolute_error(r->model, s.test);
  const double const_mae = constant_predictor_mae(s.train, s.test);
  std::printf(
      "[learning] sin(x1)*x2: %ld train / %ld val / %ld test patterns, %d epochs (best %d): "
      "MAE train %.4f val %.4f test %.4f vs constant predictor %.4f\n",
      static_cast<long>(s.train.size()), static_cast<long>(s.validation.size()),
      static_cast<long>(s.test.size()), r->epochs_run, r->best_epoch, r->train_mae, r->validation_mae,
      test_mae, const_mae);
  EXPECT_LT(test_mae, 0.1 * const_mae);
  EXPECT_EQ(r->model.kind, "toy");
  EXPECT_EQ(r->model.feature_set, "sinx-v1");
  // The training loss decreased overall.
  EXPECT_LT(r->history[static_cast<std::size_t>(r->best_epoch)].train_loss,
            0.05 * r->history.front().train_loss);
}

TEST(Trainer, EarlyStoppingRestoresTheBestValidationWeights) {
  // A big net on a few noisy training episodes overfits: validation error turns up again.
  SinProductGenerator noisy(4, 0.3);
  SeededRng rng(5);
  const Dataset train = generate_dataset(noisy, 8, rng, 0);
  SinProductGenerator clean(10, 0.0);
  const Dataset val = generate_dataset(clean, 50, rng, 1000);
  TrainerConfig cfg;
  cfg.hidden = {32, 32};
  cfg.max_epochs = 3000;
  cfg.patience = 60;
  int calls = 0;
  auto r = train_mlp(train, val, cfg, [&](const EpochRecord&) { ++calls; });
  ASSERT_TRUE(r.has_value()) << r.error().to_string();
  ASSERT_EQ(calls, r->epochs_run);
  const auto& h = r->history;
  double best = h.front().validation_mae;
  int best_epoch = 0;
  for (const EpochRecord& e : h) {
    if (e.validation_mae < best) best = e.validation_mae, best_epoch = e.epoch;
  }
  std::printf(
      "[learning] early stopping: %d epochs, best validation MAE %.4f at epoch %d, last %.4f, "
      "restored model %.4f\n",
      r->epochs_run, best, best_epoch, h.back().validation_mae, r->validation_mae);
  EXPECT_EQ(r->best_epoch, best_epoch);
  EXPECT_LT(r->epochs_run, cfg.max_epochs + 1);  // stopped by patience
  EXPECT_EQ(h.back().epoch - best_epoch, cfg.patience);
  EXPECT_GT(h.back().validation_mae, best);
  EXPECT_NEAR(r->validation_mae, best, 1e-12);  // the returned weights ARE the best epoch's
}

TEST(Trainer, RejectsBadInput) {
  Dataset empty;
  TrainerConfig cfg;
  EXPECT_FALSE(train_mlp(empty, empty, cfg).has_value());
  SinProductGenerator gen(3, 0.0);
  SeededRng rng(1);
  Dataset d = generate_dataset(gen, 3, rng);
  Dataset bad = d;
  bad.x(1, 0) = std::nan("");
  auto r = train_mlp(bad, d, cfg);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("pattern 1"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace unison
