#include "unison/nn/float_mlp.hpp"

#include <algorithm>
#include <cassert>

namespace unison {

FloatMlp::FloatMlp(const MlpModel& m)
    : acts_(m.net.activations()),
      in_mean_(m.input_mean.cast<float>()),
      in_scale_(m.input_scale.cast<float>()),
      out_scale_(m.output_scale),
      out_offset_(m.output_offset) {
  Eigen::Index widest = 0;
  for (int l = 0; l < m.net.num_layers(); ++l) {
    w_.push_back(m.net.weights(l).cast<float>());
    b_.push_back(m.net.biases(l).cast<float>());
    widest = std::max(widest, b_.back().size());
  }
  x_.setZero(m.net.num_inputs());
  a_.setZero(widest);
  b2_.setZero(widest);
}

void FloatMlp::predict(std::span<const double> in, std::span<double> out) const {
  assert(static_cast<int>(in.size()) == num_inputs() && static_cast<int>(out.size()) == num_outputs());
  x_ = (Eigen::Map<const Eigen::VectorXd>(in.data(), static_cast<Eigen::Index>(in.size())).cast<float>() -
        in_mean_)
           .cwiseProduct(in_scale_);
  const float* src = x_.data();
  Eigen::Index src_n = x_.size();
  for (std::size_t l = 0; l < w_.size(); ++l) {
    float* dst = l % 2 == 0 ? a_.data() : b2_.data();
    const Eigen::Index n = w_[l].rows();
    Eigen::Map<Eigen::VectorXf> z(dst, n);
    z.noalias() = w_[l] * Eigen::Map<const Eigen::VectorXf>(src, src_n);
    z += b_[l];
    switch (acts_[l]) {
      case Activation::Linear: break;
      case Activation::Tanh: z.array() = z.array().tanh(); break;
      case Activation::Logistic: z.array() = (1.0f + (-z.array()).exp()).inverse(); break;
      case Activation::Relu: z.array() = z.array().max(0.0f); break;
    }
    src = dst;
    src_n = n;
  }
  const Eigen::Map<const Eigen::VectorXf> y(src, src_n);
  for (Eigen::Index i = 0; i < src_n; ++i)
    out[static_cast<std::size_t>(i)] = static_cast<double>(y[i]) * out_scale_[i] + out_offset_[i];
}

}  // namespace unison
