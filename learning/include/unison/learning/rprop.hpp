#pragma once
// iRprop+ (Igel & Hüsken 2000, "Improving the Rprop learning algorithm"): Rprop with weight
// backtracking, the "RPROP" the paper trains P and Δ with (Riedmiller & Braun 1993, ref. [22]).
// Only the SIGN of each partial derivative is used; each weight has its own step size.

#include <Eigen/Core>

namespace unison {

struct RpropParams {
  double eta_plus = 1.2;    ///< step-size growth when the gradient keeps its sign
  double eta_minus = 0.5;   ///< step-size shrink on a sign change
  double delta0 = 0.1;      ///< initial step size, in the units of the (normalised) weights
  double delta_min = 1e-6;  ///< lower bound of a step size
  double delta_max = 50.0;  ///< upper bound of a step size
};

class IRpropPlus {
 public:
  IRpropPlus(Eigen::Index num_weights, RpropParams p);

  /// One full-batch update of w, given the gradient and the error E(w) at the current w.
  /// Per weight i: same sign as last time -> grow the step and move against the gradient;
  /// sign change -> shrink the step, and if the error went UP since the last call undo the
  /// previous move of w_i (backtracking), then forget g_i so the next call just moves;
  /// previous g_i zero -> move with the current step.
  void step(Eigen::VectorXd& w, const Eigen::VectorXd& grad, double error);

  [[nodiscard]] const Eigen::VectorXd& step_sizes() const { return delta_; }
  [[nodiscard]] const RpropParams& params() const { return p_; }

 private:
  RpropParams p_;
  Eigen::VectorXd delta_;      // current step size per weight
  Eigen::VectorXd last_grad_;  // g^(t-1), zeroed after a sign change
  Eigen::VectorXd last_move_;  // Δw^(t-1)
  double last_error_;
};

}  // namespace unison
