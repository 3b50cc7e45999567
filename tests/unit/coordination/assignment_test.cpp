// The abstract assignment algorithms: eq. 3 (greedy over the priority list) and eq. 1 (optimal).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "unison/coordination/assignment.hpp"

namespace unison::coordination {
namespace {

using Matrix = std::vector<std::vector<double>>;
constexpr double kInf = kInfeasible;

AssignResult greedy(const Matrix& c) {
  const int n = static_cast<int>(c.size());
  const int m = n ? static_cast<int>(c[0].size()) : 0;
  return greedy_assign(n, m, [&](int r, int a, const std::vector<int>&) { return c[r][a]; });
}

/// Brute force of eq. 1: most feasible pairs, then least total.
std::pair<int, double> brute(const Matrix& c) {
  const int n = static_cast<int>(c.size()), m = static_cast<int>(c[0].size());
  std::pair<int, double> best{-1, 0.0};
  std::vector<int> slot(n, -1);
  std::vector<char> used(m, 0);
  auto rec = [&](auto&& self, int r, int pairs, double total) -> void {
    if (r == n) {
      if (pairs > best.first || (pairs == best.first && total < best.second - 1e-9)) best = {pairs, total};
      return;
    }
    self(self, r + 1, pairs, total);  // no_operation
    for (int a = 0; a < m; ++a) {
      if (used[a] || c[r][a] == kInf) continue;
      used[a] = 1;
      self(self, r + 1, pairs + 1, total + c[r][a]);
      used[a] = 0;
    }
  };
  rec(rec, 0, 0, 0.0);
  return best;
}

TEST(GreedyAssign, TakesActionsInPriorityOrder) {
  // Robot 0 is best at everything; the first (most important) action gets it even though the
  // sum would be smaller with robot 0 on action 1 (eq. 3 is not eq. 1).
  const Matrix c{{1.0, 1.0}, {2.0, 10.0}};
  const auto g = greedy(c);
  EXPECT_EQ(g.robot_of_slot[0], 0);
  EXPECT_EQ(g.robot_of_slot[1], 1);
  EXPECT_DOUBLE_EQ(g.total, 11.0);
  const auto o = optimal_assign(c);
  EXPECT_DOUBLE_EQ(o.total, 3.0);
  EXPECT_EQ(o.robot_of_slot[0], 1);
}

TEST(GreedyAssign, InfeasibleActionsStayUnassignedAndRobotsIdle) {
  const Matrix c{{kInf, 3.0, kInf}, {kInf, 1.0, kInf}, {kInf, kInf, kInf}};
  const auto g = greedy(c);
  EXPECT_EQ(g.robot_of_slot[0], -1);  // nobody can
  EXPECT_EQ(g.robot_of_slot[1], 1);   // the cheaper one
  EXPECT_EQ(g.robot_of_slot[2], -1);
  EXPECT_EQ(g.slot_of_robot[0], -1);  // no_operation
  EXPECT_EQ(g.slot_of_robot[2], -1);
}

TEST(GreedyAssign, TiesGoToTheLowerIndex) {
  const Matrix c{{5.0, 1.0}, {5.0, 1.0}, {5.0, 1.0}};
  const auto g = greedy(c);
  EXPECT_EQ(g.robot_of_slot[0], 0);
  EXPECT_EQ(g.robot_of_slot[1], 1);
}

TEST(GreedyAssign, SeesTheHigherPriorityAssignment) {
  // Action 1 is only feasible for the robot that was NOT given action 0 (like receive_pass).
  const auto g = greedy_assign(2, 2, [](int r, int a, const std::vector<int>& ros) {
    if (a == 0) return r == 0 ? 1.0 : 2.0;
    return ros[0] == r ? kInf : 7.0;
  });
  EXPECT_EQ(g.robot_of_slot[0], 0);
  EXPECT_EQ(g.robot_of_slot[1], 1);
}

TEST(OptimalAssign, MatchesBruteForceOnRandomCases) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 20.0);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 5), m = 1 + static_cast<int>(rng() % 6);
    Matrix c(n, std::vector<double>(m));
    for (auto& row : c)
      for (auto& x : row) x = (rng() % 5 == 0) ? kInf : std::round(u(rng) * 10) / 10;
    const auto o = optimal_assign(c);
    const auto b = brute(c);
    int pairs = 0;
    for (int s : o.slot_of_robot) pairs += s >= 0;
    ASSERT_EQ(pairs, b.first) << "trial " << trial;
    ASSERT_NEAR(o.total, b.second, 1e-9) << "trial " << trial;
    ++checked;
  }
  std::printf("optimal == brute force on %d random cases\n", checked);
}

TEST(GreedyVsOptimal, AgreeWhenEveryActionHasItsOwnCheapestRobot) {
  // n robots, n actions, the cheapest robot of every action distinct: the greedy gives each
  // action its column minimum, which is the lower bound of eq. 1, so both must agree.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(5.0, 30.0);
  int agreed = 0, differ_random = 0, trials = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 5);
    std::vector<int> perm(n);
    std::iota(perm.begin(), perm.end(), 0);
    std::shuffle(perm.begin(), perm.end(), rng);
    Matrix c(n, std::vector<double>(n));
    for (int r = 0; r < n; ++r)
      for (int a = 0; a < n; ++a) c[r][a] = u(rng);
    for (int a = 0; a < n; ++a) c[perm[a]][a] = u(rng) * 0.1;  // < 3 < any other entry
    const auto g = greedy(c);
    const auto o = optimal_assign(c);
    ++trials;
    ASSERT_NEAR(g.total, o.total, 1e-9);
    ASSERT_EQ(g.slot_of_robot, o.slot_of_robot);
    ++agreed;
    // Unstructured matrices: the greedy is never better than the optimum.
    Matrix d(n, std::vector<double>(n));
    for (auto& row : d)
      for (auto& x : row) x = u(rng);
    const auto gd = greedy(d), od = optimal_assign(d);
    ASSERT_GE(gd.total + 1e-9, od.total);
    differ_random += std::fabs(gd.total - od.total) > 1e-9;
  }
  std::printf("greedy == optimal on %d/%d structured cases; on random ones they differ in %d/%d\n", agreed,
              trials, differ_random, trials);
}

TEST(GreedyAssignBounded, EqualsThePlainGreedyWithoutAWindow) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 6), m = 1 + static_cast<int>(rng() % 6);
    Matrix c(n, std::vector<double>(m));
    for (auto& row : c)
      for (auto& x : row) x = rng() % 7 == 0 ? kInf : std::round(u(rng));  // rounded: many exact ties
    Matrix lb = c;
    for (auto& row : lb)
      for (auto& x : row) x = x == kInf ? 5.0 : x - u(rng) * 0.3;  // bounds <= costs
    const auto b = greedy_assign_bounded(
        n, m, [&](int r, int a, const std::vector<int>&) { return c[r][a]; },
        [&](int r, int a) { return lb[r][a]; });
    ASSERT_EQ(b.slot_of_robot, greedy(c).slot_of_robot) << "trial " << trial;
  }
}

TEST(GreedyAssignBounded, NearTiesGoToThePreferredRobotThenTheLowerIndex) {
  // Action 0 has a window of 0.5 + 10% of the least cost: 5.0 -> within 6.0.
  const Matrix c{{5.8, 1.0}, {5.0, 1.0}, {6.5, 1.0}, {5.9, 1.0}};
  const auto cost = [&](int r, int a, const std::vector<int>&) { return c[r][a]; };
  const auto bound = [&](int r, int a) { return c[r][a]; };  // tight: the window must widen the search
  const auto window = [](int a, double least) { return a == 0 ? 0.5 + 0.1 * least : 0.0; };
  auto run = [&](std::vector<int> rank) {
    return greedy_assign_bounded(4, 2, cost, bound, window,
                                 [rank](int r, int) { return rank[static_cast<std::size_t>(r)]; });
  };
  // No preference: the lowest index within the window (0 at 5.8), not the cheapest (1 at 5.0).
  auto g = run({1, 1, 1, 1});
  EXPECT_EQ(g.robot_of_slot[0], 0);
  EXPECT_DOUBLE_EQ(g.cost_of_robot[0], 5.8);
  EXPECT_EQ(g.robot_of_slot[1], 1);  // no window on action 1: plain argmin, tie to the lower index
  // The preferred robot within the window, even at a higher index and cost.
  EXPECT_EQ(run({1, 1, 1, 0}).robot_of_slot[0], 3);
  // Beyond the window the preference does not count.
  EXPECT_EQ(run({1, 1, 0, 1}).robot_of_slot[0], 0);
}

}  // namespace
}  // namespace unison::coordination
