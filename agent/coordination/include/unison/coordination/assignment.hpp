#pragma once
// The two assignment algorithms of the paper on an abstract cost c(r, a), independent of soccer:
//  * greedy_assign(): eq. 3 exactly. Every robot starts with no_operation; the actions are taken
//    in priority order (eq. 4: index 0 first); an action goes to the idle robot of least cost if
//    that cost is finite (eq. 5: infinite = infeasible). The cost callback sees the assignment of
//    the higher-priority actions made so far (section 3.2: "P can already rely on the knowledge
//    which robot is to perform a more important action"). Ties go to the lower robot index
//    (callers order robots by uniform number), so equal inputs give equal outputs on every agent.
//  * optimal_assign(): eq. 1, min sum of c(r, S(r)) over injective S, by the Hungarian method
//    (O(n^2 m)); pairs of infinite cost are never chosen (the robot gets no_operation instead).

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace unison::coordination {

inline constexpr double kInfeasible = std::numeric_limits<double>::infinity();

struct AssignResult {
  std::vector<int> slot_of_robot;     ///< per robot: its action index, -1 = no_operation
  std::vector<int> robot_of_slot;     ///< per action: its robot index, -1 = nobody
  std::vector<double> cost_of_robot;  ///< the cost the assignment used (kInfeasible for no_operation)
  double total = 0.0;                 ///< sum over assigned robots
};

/// Eq. 3. cost(r, a, robot_of_slot) -> c(r, a) given the actions 0..a-1 assigned so far
/// (robot_of_slot[a'] for a' < a is final, -1 = nobody).
template <class CostFn>
AssignResult greedy_assign(int n_robots, int n_slots, CostFn&& cost) {
  AssignResult res;
  res.slot_of_robot.assign(static_cast<std::size_t>(n_robots), -1);
  res.robot_of_slot.assign(static_cast<std::size_t>(n_slots), -1);
  res.cost_of_robot.assign(static_cast<std::size_t>(n_robots), kInfeasible);
  int idle = n_robots;
  for (int a = 0; a < n_slots && idle > 0; ++a) {
    int best = -1;
    double best_cost = kInfeasible;
    for (int r = 0; r < n_robots; ++r) {
      if (res.slot_of_robot[static_cast<std::size_t>(r)] >= 0) continue;
      const double c = cost(r, a, static_cast<const std::vector<int>&>(res.robot_of_slot));
      if (c < best_cost) {  // strict: the lower index keeps a tie
        best_cost = c;
        best = r;
      }
    }
    if (best < 0) continue;  // min c = infinity: the action stays unassigned
    res.slot_of_robot[static_cast<std::size_t>(best)] = a;
    res.robot_of_slot[static_cast<std::size_t>(a)] = best;
    res.cost_of_robot[static_cast<std::size_t>(best)] = best_cost;
    res.total += best_cost;
    --idle;
  }
  return res;
}

/// Eq. 3 with branch and bound: `lower_bound(r, a)` <= cost(r, a) for every r, a (may be
/// -infinity). The idle robots are tried in increasing bound order and a robot whose bound exceeds
/// the best cost found is not evaluated; with `window` 0 the result is identical to greedy_assign
/// (same argmin, same tie-breaking by index) whenever the bounds hold.
/// Near ties: an action a with window(a, c_min) > 0 goes, among the idle robots whose cost is
/// within that window of the least cost c_min, to the one of least preference(r, a), then the
/// lower index. Costs that close differ between the agents' views by less than their errors; a
/// rule on what every agent knows alike decides them.
template <class CostFn, class BoundFn, class WindowFn, class PreferFn>
AssignResult greedy_assign_bounded(int n_robots, int n_slots, CostFn&& cost, BoundFn&& lower_bound,
                                   WindowFn&& window, PreferFn&& preference) {
  AssignResult res;
  res.slot_of_robot.assign(static_cast<std::size_t>(n_robots), -1);
  res.robot_of_slot.assign(static_cast<std::size_t>(n_slots), -1);
  res.cost_of_robot.assign(static_cast<std::size_t>(n_robots), kInfeasible);
  std::vector<std::pair<double, int>> order, evaluated;
  order.reserve(static_cast<std::size_t>(n_robots));
  evaluated.reserve(static_cast<std::size_t>(n_robots));
  int idle = n_robots;
  for (int a = 0; a < n_slots && idle > 0; ++a) {
    order.clear();
    evaluated.clear();
    for (int r = 0; r < n_robots; ++r)
      if (res.slot_of_robot[static_cast<std::size_t>(r)] < 0) order.emplace_back(lower_bound(r, a), r);
    std::sort(order.begin(), order.end());
    int best = -1;
    double best_cost = kInfeasible;
    for (const auto& [lb, r] : order) {
      // (The window grows with the least cost: a bound beyond the current one's stays beyond.)
      if (lb > best_cost + (best >= 0 ? window(a, best_cost) : 0.0)) break;
      const double c = cost(r, a, static_cast<const std::vector<int>&>(res.robot_of_slot));
      evaluated.emplace_back(c, r);
      if (c < best_cost || (c == best_cost && best >= 0 && r < best && c < kInfeasible)) {
        best_cost = c;
        best = r;
      }
    }
    if (best < 0) continue;
    if (const double w = window(a, best_cost); w > 0.0) {
      const double limit = best_cost + w;
      const auto key = [&](int r) { return std::pair{preference(r, a), r}; };
      for (const auto& [c, r] : evaluated)
        if (c <= limit && key(r) < key(best)) {
          best = r;
          best_cost = c;
        }
    }
    res.slot_of_robot[static_cast<std::size_t>(best)] = a;
    res.robot_of_slot[static_cast<std::size_t>(a)] = best;
    res.cost_of_robot[static_cast<std::size_t>(best)] = best_cost;
    res.total += best_cost;
    --idle;
  }
  return res;
}

template <class CostFn, class BoundFn>
AssignResult greedy_assign_bounded(int n_robots, int n_slots, CostFn&& cost, BoundFn&& lower_bound) {
  return greedy_assign_bounded(
      n_robots, n_slots, cost, lower_bound, [](int, double) { return 0.0; }, [](int, int) { return 0; });
}

/// Eq. 1 on a full matrix cost[r][a] (robots x actions; kInfeasible allowed). Among the
/// assignments with the most feasible pairs, the one of least total cost.
AssignResult optimal_assign(const std::vector<std::vector<double>>& cost);

}  // namespace unison::coordination
