#pragma once
// A trained model (MlpModel: input normalisation, network, output scaling) in single precision,
// for inference only: the players evaluate the projector P and the dynamics Δ tens of times a
// cycle, and in float an SSE register holds 4 values instead of 2 for the matrix-vector products,
// and Eigen 3.4 vectorises tanh for float only (a rational approximation). Outputs agree with
// MlpModel::predict to ~1e-6 relative (far below the nets' errors); training and the figures it
// prints stay in double. Holds its own buffers: one FloatMlp per thread.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "unison/nn/model.hpp"

namespace unison {

class FloatMlp {
 public:
  explicit FloatMlp(const MlpModel& m);

  /// Raw features in, raw outputs out (as MlpModel::predict); no allocation.
  void predict(std::span<const double> in, std::span<double> out) const;

  [[nodiscard]] int num_inputs() const { return static_cast<int>(in_mean_.size()); }
  [[nodiscard]] int num_outputs() const { return static_cast<int>(out_scale_.size()); }

 private:
  std::vector<Eigen::MatrixXf> w_;
  std::vector<Eigen::VectorXf> b_;
  std::vector<Activation> acts_;
  Eigen::VectorXf in_mean_, in_scale_;
  Eigen::VectorXd out_scale_, out_offset_;  ///< the output is scaled back in double
  mutable Eigen::VectorXf x_, a_, b2_;      ///< the normalised input and the ping-pong activations
};

}  // namespace unison
