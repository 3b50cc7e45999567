#include "unison/nn/mlp.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace unison {
namespace {

// f applied in place to z (the pre-activations); the same code serves one sample and a batch.
template <typename D>
void apply_activation(Activation a, Eigen::DenseBase<D>& z) {
  switch (a) {
    case Activation::Linear: break;
    case Activation::Tanh:
      // tanh z = 1 - 2 / (e^{2z} + 1), on Eigen's vectorised exp (Eigen 3.4's tanh for double is
      // scalar std::tanh, 3x slower here). Absolute error ~1e-16; the clamp keeps e^{2z} finite.
      z.derived().array() = 1.0 - 2.0 / ((2.0 * z.derived().array().min(40.0)).exp() + 1.0);
      break;
    case Activation::Logistic: z.derived().array() = (1.0 + (-z.derived().array()).exp()).inverse(); break;
    case Activation::Relu: z.derived().array() = z.derived().array().max(0.0); break;
  }
}

// d *= f'(z), written in terms of the activation value act = f(z).
template <typename A, typename D>
void times_derivative(Activation a, const Eigen::DenseBase<A>& act, Eigen::DenseBase<D>& d) {
  switch (a) {
    case Activation::Linear: break;
    case Activation::Tanh: d.derived().array() *= 1.0 - act.derived().array().square(); break;
    case Activation::Logistic:
      d.derived().array() *= act.derived().array() * (1.0 - act.derived().array());
      break;
    case Activation::Relu:
      d.derived().array() *= (act.derived().array() > 0.0).template cast<double>();
      break;
  }
}

}  // namespace

std::string_view to_string(Activation a) {
  switch (a) {
    case Activation::Linear: return "linear";
    case Activation::Tanh: return "tanh";
    case Activation::Logistic: return "logistic";
    case Activation::Relu: return "relu";
  }
  return "linear";
}

std::optional<Activation> activation_from_string(std::string_view name) {
  for (Activation a : {Activation::Linear, Activation::Tanh, Activation::Logistic, Activation::Relu}) {
    if (to_string(a) == name) return a;
  }
  return std::nullopt;
}

Expected<Mlp> Mlp::create(std::vector<int> layer_sizes, std::vector<Activation> activations) {
  if (layer_sizes.size() < 2) return unexpected("an MLP needs at least an input and an output layer");
  if (activations.size() != layer_sizes.size() - 1) {
    return unexpected("expected " + std::to_string(layer_sizes.size() - 1) + " activations, got " +
                      std::to_string(activations.size()));
  }
  for (int n : layer_sizes) {
    if (n <= 0) return unexpected("layer size " + std::to_string(n) + " is not positive");
  }
  Mlp m;
  m.sizes_ = std::move(layer_sizes);
  m.acts_ = std::move(activations);
  Eigen::Index off = 0;
  for (std::size_t l = 0; l + 1 < m.sizes_.size(); ++l) {
    m.w_offset_.push_back(off);
    off += static_cast<Eigen::Index>(m.sizes_[l]) * m.sizes_[l + 1];
    m.b_offset_.push_back(off);
    off += m.sizes_[l + 1];
  }
  m.widest_ = *std::max_element(m.sizes_.begin(), m.sizes_.end());
  m.params_ = Eigen::VectorXd::Zero(off);
  return m;
}

void Mlp::init_random(Rng& rng) {
  params_.setZero();
  for (int l = 0; l < num_layers(); ++l) {
    const double r = std::sqrt(6.0 / (sizes_[l] + sizes_[l + 1]));
    auto w = weights(l);
    for (Eigen::Index j = 0; j < w.cols(); ++j) {
      for (Eigen::Index i = 0; i < w.rows(); ++i) w(i, j) = rng.uniform(-r, r);
    }
  }
}

Eigen::Map<const Eigen::MatrixXd> Mlp::weights(int l) const {
  return {params_.data() + w_offset_[l], sizes_[l + 1], sizes_[l]};
}
Eigen::Map<Eigen::MatrixXd> Mlp::weights(int l) {
  return {params_.data() + w_offset_[l], sizes_[l + 1], sizes_[l]};
}
Eigen::Map<const Eigen::VectorXd> Mlp::biases(int l) const {
  return {params_.data() + b_offset_[l], sizes_[l + 1]};
}
Eigen::Map<Eigen::VectorXd> Mlp::biases(int l) { return {params_.data() + b_offset_[l], sizes_[l + 1]}; }

Mlp::Scratch Mlp::make_scratch() const {
  return {Eigen::VectorXd::Zero(widest_), Eigen::VectorXd::Zero(widest_)};
}

Mlp::BatchScratch Mlp::make_batch_scratch(Eigen::Index chunk) const {
  BatchScratch s;
  for (int l = 0; l < num_layers(); ++l) {
    s.act.emplace_back(sizes_[l + 1], chunk);
    s.delta.emplace_back(sizes_[l + 1], chunk);
  }
  return s;
}

void Mlp::forward(std::span<const double> in, std::span<double> out, Scratch& s) const {
  assert(static_cast<int>(in.size()) == num_inputs() && static_cast<int>(out.size()) == num_outputs());
  assert(s.a.size() >= widest_ && s.b.size() >= widest_);
  const double* src = in.data();
  const int last = num_layers() - 1;
  for (int l = 0; l <= last; ++l) {
    // layer 0 reads `in` and writes a; then b, a, ...; the last layer writes straight into out.
    double* dst = l == last ? out.data() : (l % 2 == 0 ? s.a.data() : s.b.data());
    Eigen::Map<const Eigen::VectorXd> x(src, sizes_[l]);
    Eigen::Map<Eigen::VectorXd> z(dst, sizes_[l + 1]);
    z.noalias() = weights(l) * x;
    z += biases(l);
    apply_activation(acts_[l], z);
    src = dst;
  }
}

Eigen::VectorXd Mlp::forward(const Eigen::VectorXd& in) const {
  Scratch s = make_scratch();
  Eigen::VectorXd out(num_outputs());
  forward(std::span<const double>(in.data(), static_cast<std::size_t>(in.size())),
          std::span<double>(out.data(), static_cast<std::size_t>(out.size())), s);
  return out;
}

Eigen::MatrixXd Mlp::forward_batch(const Eigen::MatrixXd& in) const {
  assert(in.rows() == num_inputs());
  Eigen::MatrixXd a = in;
  for (int l = 0; l < num_layers(); ++l) {
    Eigen::MatrixXd z = weights(l) * a;
    z.colwise() += biases(l);
    apply_activation(acts_[l], z);
    a = std::move(z);
  }
  return a;
}

double Mlp::loss_and_gradient(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y, Eigen::VectorXd& grad,
                              BatchScratch& s) const {
  const Eigen::Index n = x.cols();
  assert(n > 0 && x.rows() == num_inputs() && y.rows() == num_outputs() && y.cols() == n);
  assert(static_cast<int>(s.act.size()) == num_layers() && s.act[0].cols() > 0);
  grad.setZero(num_parameters());
  const Eigen::Index chunk = s.act[0].cols();
  const int last = num_layers() - 1;
  double sse = 0.0;
  for (Eigen::Index c0 = 0; c0 < n; c0 += chunk) {
    const Eigen::Index b = std::min(chunk, n - c0);
    const auto in0 = x.middleCols(c0, b);
    for (int l = 0; l <= last; ++l) {
      auto z = s.act[l].leftCols(b);
      if (l == 0) {
        z.noalias() = weights(0) * in0;
      } else {
        z.noalias() = weights(l) * s.act[l - 1].leftCols(b);
      }
      z.colwise() += biases(l);
      apply_activation(acts_[l], z);
    }
    auto err = s.delta[last].leftCols(b);
    err = s.act[last].leftCols(b) - y.middleCols(c0, b);
    sse += err.squaredNorm();
    for (int l = last; l >= 0; --l) {
      auto d = s.delta[l].leftCols(b);
      const auto act = s.act[l].leftCols(b);
      times_derivative(acts_[l], act, d);
      Eigen::Map<Eigen::MatrixXd> gw(grad.data() + w_offset_[l], sizes_[l + 1], sizes_[l]);
      if (l == 0) {
        gw.noalias() += d * in0.transpose();
      } else {
        gw.noalias() += d * s.act[l - 1].leftCols(b).transpose();
      }
      Eigen::Map<Eigen::VectorXd> gb(grad.data() + b_offset_[l], sizes_[l + 1]);
      gb += d.rowwise().sum();
      if (l > 0) s.delta[l - 1].leftCols(b).noalias() = weights(l).transpose() * d;
    }
  }
  grad /= static_cast<double>(n);
  return 0.5 * sse / static_cast<double>(n);
}

double Mlp::loss(const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) const {
  const Eigen::Index n = x.cols();
  assert(n > 0 && y.cols() == n);
  constexpr Eigen::Index kChunk = 4096;
  double sse = 0.0;
  for (Eigen::Index c0 = 0; c0 < n; c0 += kChunk) {
    const Eigen::Index b = std::min(kChunk, n - c0);
    sse += (forward_batch(x.middleCols(c0, b)) - y.middleCols(c0, b)).squaredNorm();
  }
  return 0.5 * sse / static_cast<double>(n);
}

}  // namespace unison
