#pragma once
// Supervised training of an MLP with full-batch iRprop+ and validation-based early stopping
// (paper 3.2: "P was trained with around 300.000 patterns using a network with input, output,
// and two hidden layers ... Using validation patterns for early stopping [24] the trained
// network achieved an average error of 0.13 seconds per prediction on a test set").
//
// Inputs and outputs are normalised with the TRAINING set's mean and standard deviation; the
// returned MlpModel carries that normalisation, so it maps raw features to raw outputs.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/learning/dataset.hpp"
#include "unison/learning/rprop.hpp"
#include "unison/nn/model.hpp"

namespace unison {

struct TrainerConfig {
  std::vector<int> hidden{32, 32};  ///< hidden layer sizes (the paper: two hidden layers)
  Activation hidden_activation = Activation::Tanh;
  Activation output_activation = Activation::Linear;
  RpropParams rprop{};
  int max_epochs = 2000;      ///< [epochs] full-batch iRprop+ updates at most
  int patience = 100;         ///< [epochs] stop when the validation MAE has not improved for this long
  std::uint64_t seed = 1;     ///< initial weights
  Eigen::Index chunk = 4096;  ///< [patterns] per batch block in the gradient pass (memory bound)
  int threads = 1;            ///< gradient pass split over this many threads (same result up to rounding)
  std::string kind = "mlp";   ///< copied into the model / weight file
  std::string feature_set = "none";  ///< copied into the model / weight file
};

struct EpochRecord {
  int epoch = 0;              ///< number of updates made before this evaluation (0 = initial weights)
  double train_loss = 0.0;    ///< 1/(2N) sum of squared errors, normalised outputs
  double validation_mae = 0;  ///< mean absolute error on the validation set [raw output units]
};

struct TrainResult {
  MlpModel model;  ///< the weights of the best validation epoch
  int best_epoch = 0;
  int epochs_run = 0;      ///< evaluations made (history.size())
  double train_mae = 0.0;  ///< of the returned model [raw output units]
  double validation_mae = 0.0;
  std::vector<EpochRecord> history;
};

/// Mean absolute error of the model on d, averaged over patterns and outputs [raw units].
[[nodiscard]] double mean_absolute_error(const MlpModel& m, const Dataset& d);

/// Mean and 1/stddev per column of x (scale 1 where a column is constant).
void fit_normalisation(const Eigen::MatrixXd& x, Eigen::VectorXd& mean, Eigen::VectorXd& scale);

/// Trains on `train`, early-stops on `validation` (which must not be empty). `on_epoch`, if set,
/// sees every evaluation (progress reports). Errors: empty/invalid sets, mismatched widths.
[[nodiscard]] Expected<TrainResult> train_mlp(const Dataset& train, const Dataset& validation,
                                              const TrainerConfig& config,
                                              const std::function<void(const EpochRecord&)>& on_epoch = {});

}  // namespace unison
