#include "unison/learning/trainer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace unison {
namespace {

// Column-per-pattern matrices (what Mlp's batch passes take), normalised.
Eigen::MatrixXd normalised_t(const Eigen::MatrixXd& rows, const Eigen::VectorXd& mean,
                             const Eigen::VectorXd& scale) {
  return ((rows.transpose().colwise() - mean).array().colwise() * scale.array()).matrix();
}

// The full-batch loss and gradient, with the patterns split column-wise over threads: each part
// gets its own gradient and scratch; E and dE/dw are the pattern-weighted means of the parts
// (E = 1/(2N) sum is a mean over patterns, so the parts combine exactly up to rounding).
class ParallelGradient {
 public:
  ParallelGradient(const Mlp& mlp, const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, int threads,
                   Eigen::Index chunk) {
    const Eigen::Index n = x.cols();
    const auto parts =
        static_cast<Eigen::Index>(std::clamp<Eigen::Index>(threads, 1, std::max<Eigen::Index>(1, n)));
    for (Eigen::Index p = 0; p < parts; ++p) {
      const Eigen::Index b = n * p / parts, e = n * (p + 1) / parts;
      Part part;
      part.x = x.middleCols(b, e - b);
      part.y = y.middleCols(b, e - b);
      part.weight = static_cast<double>(e - b) / static_cast<double>(n);
      part.scratch = mlp.make_batch_scratch(std::min(chunk, e - b));
      part.grad.resize(mlp.num_parameters());
      parts_.push_back(std::move(part));
    }
  }
  double operator()(const Mlp& mlp, Eigen::VectorXd& grad) {
    if (parts_.size() == 1) {
      Part& p = parts_.front();
      return mlp.loss_and_gradient(p.x, p.y, grad, p.scratch);
    }
    std::vector<std::thread> pool;
    for (std::size_t i = 1; i < parts_.size(); ++i) {
      pool.emplace_back(
          [&mlp, &p = parts_[i]] { p.loss = mlp.loss_and_gradient(p.x, p.y, p.grad, p.scratch); });
    }
    Part& first = parts_.front();
    first.loss = mlp.loss_and_gradient(first.x, first.y, first.grad, first.scratch);
    for (auto& t : pool) t.join();
    double loss = 0.0;
    grad.setZero(mlp.num_parameters());
    for (const Part& p : parts_) {
      loss += p.weight * p.loss;
      grad += p.weight * p.grad;
    }
    return loss;
  }

 private:
  struct Part {
    Eigen::MatrixXd x, y;
    double weight = 1.0, loss = 0.0;
    Mlp::BatchScratch scratch;
    Eigen::VectorXd grad;
  };
  std::vector<Part> parts_;
};

}  // namespace

double mean_absolute_error(const MlpModel& m, const Dataset& d) {
  if (d.size() == 0) return 0.0;
  constexpr Eigen::Index kChunk = 4096;
  double sum = 0.0;
  for (Eigen::Index c0 = 0; c0 < d.size(); c0 += kChunk) {
    const Eigen::Index b = std::min(kChunk, d.size() - c0);
    const Eigen::MatrixXd pred = m.predict_batch(d.x.middleRows(c0, b).transpose());
    sum += (pred - d.y.middleRows(c0, b).transpose()).cwiseAbs().sum();
  }
  return sum / static_cast<double>(d.size() * d.num_outputs());
}

void fit_normalisation(const Eigen::MatrixXd& x, Eigen::VectorXd& mean, Eigen::VectorXd& scale) {
  const auto n = static_cast<double>(x.rows());
  mean = x.colwise().mean().transpose();
  scale.resize(x.cols());
  for (Eigen::Index j = 0; j < x.cols(); ++j) {
    const double var = (x.col(j).array() - mean(j)).square().sum() / std::max(1.0, n);
    scale(j) = var > 1e-24 ? 1.0 / std::sqrt(var) : 1.0;
  }
}

Expected<TrainResult> train_mlp(const Dataset& train, const Dataset& validation, const TrainerConfig& config,
                                const std::function<void(const EpochRecord&)>& on_epoch) {
  if (auto ok = train.validate(); !ok) return unexpected("training set: " + ok.error().message);
  if (auto ok = validation.validate(); !ok) return unexpected("validation set: " + ok.error().message);
  if (train.size() == 0 || validation.size() == 0)
    return unexpected("training and validation sets must not be empty");
  if (validation.num_inputs() != train.num_inputs() || validation.num_outputs() != train.num_outputs()) {
    return unexpected("validation set width differs from the training set");
  }
  if (config.chunk <= 0 || config.max_epochs < 0 || config.patience <= 0 || config.threads <= 0)
    return unexpected("bad trainer config");

  std::vector<int> sizes{static_cast<int>(train.num_inputs())};
  sizes.insert(sizes.end(), config.hidden.begin(), config.hidden.end());
  sizes.push_back(static_cast<int>(train.num_outputs()));
  std::vector<Activation> acts(config.hidden.size(), config.hidden_activation);
  acts.push_back(config.output_activation);
  auto net = Mlp::create(sizes, acts);
  if (!net) return unexpected(net.error());
  SeededRng rng(config.seed);
  net->init_random(rng);

  MlpModel model = MlpModel::identity(config.kind, config.feature_set, std::move(*net));
  fit_normalisation(train.x, model.input_mean, model.input_scale);
  Eigen::VectorXd y_mean, y_inv_std;
  fit_normalisation(train.y, y_mean, y_inv_std);
  model.output_offset = y_mean;
  model.output_scale = y_inv_std.cwiseInverse();

  const Eigen::MatrixXd xt = normalised_t(train.x, model.input_mean, model.input_scale);
  const Eigen::MatrixXd yt = normalised_t(train.y, y_mean, y_inv_std);
  const Eigen::MatrixXd xv = normalised_t(validation.x, model.input_mean, model.input_scale);
  const Eigen::MatrixXd yv = validation.y.transpose();  // raw: the MAE is reported in raw units
  const double inv_val = 1.0 / static_cast<double>(yv.size());

  Mlp& mlp = model.net;
  ParallelGradient gradient(mlp, xt, yt, config.threads, config.chunk);
  IRpropPlus rprop(mlp.num_parameters(), config.rprop);
  Eigen::VectorXd grad(mlp.num_parameters());
  Eigen::VectorXd best = mlp.parameters();

  TrainResult result;
  double best_mae = std::numeric_limits<double>::infinity();
  for (int epoch = 0; epoch <= config.max_epochs; ++epoch) {
    const double loss = gradient(mlp, grad);
    // Validation MAE of the current weights, in raw units (forward pass over the whole set).
    Eigen::MatrixXd pv = mlp.forward_batch(xv);
    pv = (pv.array().colwise() * model.output_scale.array()).matrix();
    pv.colwise() += model.output_offset;
    const double mae = (pv - yv).cwiseAbs().sum() * inv_val;
    const EpochRecord rec{epoch, loss, mae};
    result.history.push_back(rec);
    if (on_epoch) on_epoch(rec);
    if (mae < best_mae) {
      best_mae = mae;
      best = mlp.parameters();
      result.best_epoch = epoch;
    }
    if (epoch - result.best_epoch >= config.patience || epoch == config.max_epochs || !std::isfinite(loss))
      break;
    rprop.step(mlp.parameters(), grad, loss);
  }
  mlp.parameters() = best;
  result.epochs_run = static_cast<int>(result.history.size());
  result.validation_mae = mean_absolute_error(model, validation);
  result.train_mae = mean_absolute_error(model, train);
  result.model = std::move(model);
  return result;
}

}  // namespace unison
