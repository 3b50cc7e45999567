#include "unison/learning/rprop.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

namespace unison {

IRpropPlus::IRpropPlus(Eigen::Index num_weights, RpropParams p)
    : p_(p),
      delta_(Eigen::VectorXd::Constant(num_weights, p.delta0)),
      last_grad_(Eigen::VectorXd::Zero(num_weights)),
      last_move_(Eigen::VectorXd::Zero(num_weights)),
      last_error_(std::numeric_limits<double>::infinity()) {}

void IRpropPlus::step(Eigen::VectorXd& w, const Eigen::VectorXd& grad, double error) {
  assert(w.size() == delta_.size() && grad.size() == delta_.size());
  const bool error_rose = error > last_error_;
  // Written as whole-vector array operations (vectorised by Eigen), one select per case.
  const auto g = grad.array();
  const Eigen::ArrayXd prod = last_grad_.array() * g;
  const Eigen::ArrayXd sign = (g > 0.0).cast<double>() - (g < 0.0).cast<double>();
  const auto same = prod > 0.0;
  const auto flip = prod < 0.0;
  delta_ = same.select((delta_.array() * p_.eta_plus).min(p_.delta_max),
                       flip.select((delta_.array() * p_.eta_minus).max(p_.delta_min), delta_.array()))
               .matrix();
  // same sign or previous gradient zero: move against the gradient by the step size.
  const Eigen::ArrayXd move = -sign * delta_.array();
  // sign change: backtrack the previous move if the error rose, else stay.
  const Eigen::ArrayXd back =
      error_rose ? Eigen::ArrayXd(-last_move_.array()) : Eigen::ArrayXd::Zero(w.size());
  const Eigen::ArrayXd dw = flip.select(back, move);
  w += dw.matrix();
  // The move remembered for a later backtrack: the one just made (the undo counts as none).
  last_move_ = flip.select(Eigen::ArrayXd::Zero(w.size()), dw).matrix();
  last_grad_ = flip.select(Eigen::ArrayXd::Zero(w.size()), g).matrix();
  last_error_ = error;
}

}  // namespace unison
