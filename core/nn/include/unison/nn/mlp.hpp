#pragma once
// A multi-layer perceptron on Eigen: the network type of the neural projector P and the dynamics
// model Δ (paper sections 3.1-3.2: "multi layer networks ... trained with RPROP").
//
// Layout: layer l (1..L) maps n_{l-1} inputs to n_l units, a_l = f_l(W_l a_{l-1} + b_l).
// All weights live in ONE contiguous parameter vector (per layer: W_l column-major n_l x n_{l-1},
// then b_l), so that a trainer (RPROP) can treat the network as a flat vector and gradients have
// the same layout. Batches are column-per-pattern matrices (inputs x patterns), which makes the
// batch forward pass one matrix-matrix product per layer.
//
// Eigen is in this header on purpose: the matrices are the point of this library.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "unison/base/expected.hpp"
#include "unison/base/rng.hpp"

namespace unison {

enum class Activation : std::uint8_t { Linear, Tanh, Logistic, Relu };

/// "linear", "tanh", "logistic", "relu" (the names used in weight files).
std::string_view to_string(Activation a);
std::optional<Activation> activation_from_string(std::string_view name);

class Mlp {
 public:
  /// Preallocated buffers for single-sample inference: construct once (Mlp::make_scratch()),
  /// reuse for every call; forward() then performs no allocation.
  struct Scratch {
    Eigen::VectorXd a, b;  ///< ping-pong activation buffers, size = widest layer
  };
  /// Buffers for batch forward/backward passes over chunks of patterns.
  struct BatchScratch {
    std::vector<Eigen::MatrixXd> act;    ///< act[l]: activations of layer l (units x chunk)
    std::vector<Eigen::MatrixXd> delta;  ///< delta[l]: dE/dz of layer l
  };

  Mlp() = default;
  /// layer_sizes = {inputs, hidden..., outputs} (at least 2 entries, all > 0);
  /// activations has one entry per weight layer (layer_sizes.size() - 1). Weights start at 0.
  static Expected<Mlp> create(std::vector<int> layer_sizes, std::vector<Activation> activations);

  /// Glorot-uniform weights in +-sqrt(6 / (fan_in + fan_out)), zero biases.
  void init_random(Rng& rng);

  [[nodiscard]] int num_inputs() const { return sizes_.empty() ? 0 : sizes_.front(); }
  [[nodiscard]] int num_outputs() const { return sizes_.empty() ? 0 : sizes_.back(); }
  /// Number of weight layers (hidden layers + output layer).
  [[nodiscard]] int num_layers() const { return static_cast<int>(acts_.size()); }
  [[nodiscard]] const std::vector<int>& layer_sizes() const { return sizes_; }
  [[nodiscard]] const std::vector<Activation>& activations() const { return acts_; }
  [[nodiscard]] int widest_layer() const { return widest_; }

  /// All weights and biases, flat (layout above).
  [[nodiscard]] Eigen::VectorXd& parameters() { return params_; }
  [[nodiscard]] const Eigen::VectorXd& parameters() const { return params_; }
  [[nodiscard]] Eigen::Index num_parameters() const { return params_.size(); }
  /// Views of layer l's weights (n_l x n_{l-1}) and biases, l in 0..num_layers()-1.
  [[nodiscard]] Eigen::Map<const Eigen::MatrixXd> weights(int l) const;
  [[nodiscard]] Eigen::Map<Eigen::MatrixXd> weights(int l);
  [[nodiscard]] Eigen::Map<const Eigen::VectorXd> biases(int l) const;
  [[nodiscard]] Eigen::Map<Eigen::VectorXd> biases(int l);

  [[nodiscard]] Scratch make_scratch() const;
  [[nodiscard]] BatchScratch make_batch_scratch(Eigen::Index chunk) const;

  /// Single-sample forward pass: in.size() == num_inputs(), out.size() == num_outputs().
  /// No allocation. Agrees with forward_batch() to rounding (matrix-vector vs matrix-matrix
  /// products may sum in another order).
  void forward(std::span<const double> in, std::span<double> out, Scratch& s) const;
  /// Convenience (allocates): one sample.
  [[nodiscard]] Eigen::VectorXd forward(const Eigen::VectorXd& in) const;
  /// Batch forward: in is (num_inputs x N), returns (num_outputs x N).
  [[nodiscard]] Eigen::MatrixXd forward_batch(const Eigen::MatrixXd& in) const;

  /// Loss E = 1/(2N) * sum over patterns and outputs of (net(x) - y)^2 over the batch
  /// (x: num_inputs x N, y: num_outputs x N, N > 0) and its gradient dE/dparameters, written into
  /// grad (resized to num_parameters()). Processes `chunk` patterns at a time, so memory stays
  /// O(chunk * widest layer) for any N.
  double loss_and_gradient(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, Eigen::VectorXd& grad,
                           BatchScratch& s) const;
  /// Same loss without the gradient (forward only), chunked.
  [[nodiscard]] double loss(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) const;

  friend bool operator==(const Mlp& a, const Mlp& b) {
    return a.sizes_ == b.sizes_ && a.acts_ == b.acts_ && a.params_.size() == b.params_.size() &&
           a.params_ == b.params_;
  }

 private:
  std::vector<int> sizes_;
  std::vector<Activation> acts_;
  std::vector<Eigen::Index> w_offset_, b_offset_;  // into params_, per layer
  int widest_ = 0;
  Eigen::VectorXd params_;
};

}  // namespace unison
