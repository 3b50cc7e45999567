#include <gtest/gtest.h>

#include <cmath>

#include "unison/learning/rprop.hpp"

namespace unison {
namespace {

TEST(IRpropPlus, StepSizesFollowTheGradientSigns) {
  RpropParams p;  // eta+ 1.2, eta- 0.5, delta0 0.1
  IRpropPlus r(2, p);
  Eigen::VectorXd w(2);
  w << 1.0, -1.0;
  Eigen::VectorXd g(2);
  g << 2.0, -3.0;
  r.step(w, g, 10.0);  // first step: previous gradient 0 -> move by delta0 against the sign
  EXPECT_DOUBLE_EQ(w(0), 0.9);
  EXPECT_DOUBLE_EQ(w(1), -0.9);
  r.step(w, g, 9.0);  // same signs: steps grow to 0.12
  EXPECT_DOUBLE_EQ(r.step_sizes()(0), 0.12);
  EXPECT_DOUBLE_EQ(w(0), 0.9 - 0.12);
  EXPECT_DOUBLE_EQ(w(1), -0.9 + 0.12);
  // Weight 0's gradient flips and the error ROSE: step halves, the last move (-0.12) is undone.
  g << -1.0, -3.0;
  r.step(w, g, 9.5);
  EXPECT_DOUBLE_EQ(r.step_sizes()(0), 0.06);
  EXPECT_DOUBLE_EQ(w(0), 0.9);
  EXPECT_NEAR(r.step_sizes()(1), 0.144, 1e-15);
  EXPECT_NEAR(w(1), -0.9 + 0.12 + 0.144, 1e-15);
  // After a flip the gradient is forgotten: the next step moves by the halved step, no growth.
  r.step(w, g, 9.4);
  EXPECT_DOUBLE_EQ(r.step_sizes()(0), 0.06);
  EXPECT_DOUBLE_EQ(w(0), 0.96);
}

TEST(IRpropPlus, FlipWithoutErrorIncreaseDoesNotBacktrack) {
  IRpropPlus r(1, RpropParams{});
  Eigen::VectorXd w = Eigen::VectorXd::Constant(1, 0.0), g = Eigen::VectorXd::Constant(1, 1.0);
  r.step(w, g, 5.0);
  EXPECT_DOUBLE_EQ(w(0), -0.1);
  g(0) = -1.0;
  r.step(w, g, 4.0);  // error fell: keep w
  EXPECT_DOUBLE_EQ(w(0), -0.1);
  EXPECT_DOUBLE_EQ(r.step_sizes()(0), 0.05);
}

TEST(IRpropPlus, StepSizesStayWithinBounds) {
  RpropParams p;
  p.delta_max = 0.5;
  p.delta_min = 0.01;
  IRpropPlus r(1, p);
  Eigen::VectorXd w = Eigen::VectorXd::Zero(1), g = Eigen::VectorXd::Constant(1, 1.0);
  for (int i = 0; i < 50; ++i) r.step(w, g, 1.0);
  EXPECT_DOUBLE_EQ(r.step_sizes()(0), 0.5);
  for (int i = 0; i < 60; ++i) {
    g(0) = -g(0);
    r.step(w, g, 1.0);
  }
  EXPECT_GE(r.step_sizes()(0), 0.01);
}

TEST(IRpropPlus, MinimisesAnIllConditionedQuadratic) {
  // E = 0.5 * sum a_i (w_i - c_i)^2 with curvatures spanning 6 orders of magnitude.
  const int n = 6;
  Eigen::VectorXd a(n), c(n), w = Eigen::VectorXd::Zero(n);
  a << 1e-3, 1e-2, 1, 10, 100, 1000;
  c << 3, -2, 0.5, 7, -1, 0.25;
  IRpropPlus r(n, RpropParams{});
  double e = 0;
  for (int it = 0; it < 300; ++it) {
    const Eigen::VectorXd d = w - c;
    e = 0.5 * (a.array() * d.array().square()).sum();
    r.step(w, (a.array() * d.array()).matrix(), e);
  }
  EXPECT_LT((w - c).cwiseAbs().maxCoeff(), 1e-4) << w.transpose();
}

}  // namespace
}  // namespace unison
