#include "unison/base/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace unison {
namespace {

TEST(SeededRng, SameSeedSameSequence) {
  SeededRng a(42), b(42);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.uniform(-1, 1), b.uniform(-1, 1));
    ASSERT_EQ(a.normal(0, 1), b.normal(0, 1));
  }
}

TEST(SeededRng, MomentsAreRight) {
  SeededRng rng(7);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform(2.0, 4.0);
    ASSERT_GE(u, 2.0);
    ASSERT_LT(u, 4.0);
    su += u;
    const double g = rng.normal(1.0, 2.0);
    sn += g;
    sn2 += g * g;
  }
  EXPECT_NEAR(su / n, 3.0, 0.01);
  const double mean = sn / n;
  EXPECT_NEAR(mean, 1.0, 0.02);
  EXPECT_NEAR(std::sqrt(sn2 / n - mean * mean), 2.0, 0.02);
}

}  // namespace
}  // namespace unison
