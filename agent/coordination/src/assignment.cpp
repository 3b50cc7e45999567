#include "unison/coordination/assignment.hpp"

#include <algorithm>
#include <cmath>

namespace unison::coordination {

AssignResult optimal_assign(const std::vector<std::vector<double>>& cost) {
  const int n = static_cast<int>(cost.size());
  const int m = n == 0 ? 0 : static_cast<int>(cost.front().size());
  AssignResult res;
  res.slot_of_robot.assign(static_cast<std::size_t>(n), -1);
  res.robot_of_slot.assign(static_cast<std::size_t>(m), -1);
  res.cost_of_robot.assign(static_cast<std::size_t>(n), kInfeasible);
  if (n == 0 || m == 0) return res;
  // Infeasible pairs cost a big M larger than any sum of feasible costs, so that the method first
  // maximises the number of feasible pairs; M-pairs are dropped afterwards. Columns are padded
  // with n "no_operation" columns of cost M so that every robot can be matched (rows <= columns).
  double finite_sum = 0.0;
  for (const auto& row : cost)
    for (double c : row)
      if (std::isfinite(c)) finite_sum += std::fabs(c);
  const double big = 10.0 * (finite_sum + 1.0);
  const int cols = m + n;
  const auto at = [&](int r, int c) {
    if (c >= m) return big;
    const double v = cost[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
    return std::isfinite(v) ? v : big;
  };
  // Hungarian method with potentials (1-based; row 0 / column 0 are the virtual start).
  std::vector<double> u(static_cast<std::size_t>(n + 1), 0.0), v(static_cast<std::size_t>(cols + 1), 0.0);
  std::vector<int> p(static_cast<std::size_t>(cols + 1), 0), way(static_cast<std::size_t>(cols + 1), 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(static_cast<std::size_t>(cols + 1), kInfeasible);
    std::vector<char> used(static_cast<std::size_t>(cols + 1), 0);
    do {
      used[static_cast<std::size_t>(j0)] = 1;
      const int i0 = p[static_cast<std::size_t>(j0)];
      double delta = kInfeasible;
      int j1 = 0;
      for (int j = 1; j <= cols; ++j) {
        if (used[static_cast<std::size_t>(j)]) continue;
        const double cur =
            at(i0 - 1, j - 1) - u[static_cast<std::size_t>(i0)] - v[static_cast<std::size_t>(j)];
        if (cur < minv[static_cast<std::size_t>(j)]) {
          minv[static_cast<std::size_t>(j)] = cur;
          way[static_cast<std::size_t>(j)] = j0;
        }
        if (minv[static_cast<std::size_t>(j)] < delta) {
          delta = minv[static_cast<std::size_t>(j)];
          j1 = j;
        }
      }
      for (int j = 0; j <= cols; ++j) {
        if (used[static_cast<std::size_t>(j)]) {
          u[static_cast<std::size_t>(p[static_cast<std::size_t>(j)])] += delta;
          v[static_cast<std::size_t>(j)] -= delta;
        } else {
          minv[static_cast<std::size_t>(j)] -= delta;
        }
      }
      j0 = j1;
    } while (p[static_cast<std::size_t>(j0)] != 0);
    do {
      const int j1 = way[static_cast<std::size_t>(j0)];
      p[static_cast<std::size_t>(j0)] = p[static_cast<std::size_t>(j1)];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= m; ++j) {
    const int r = p[static_cast<std::size_t>(j)] - 1;
    if (r < 0) continue;
    const double c = cost[static_cast<std::size_t>(r)][static_cast<std::size_t>(j - 1)];
    if (!std::isfinite(c)) continue;
    res.slot_of_robot[static_cast<std::size_t>(r)] = j - 1;
    res.robot_of_slot[static_cast<std::size_t>(j - 1)] = r;
    res.cost_of_robot[static_cast<std::size_t>(r)] = c;
    res.total += c;
  }
  return res;
}

}  // namespace unison::coordination
