#pragma once
// c(r, a) of eq. 5 for the (teammate, slot) pairs of one view's priority list, given the
// assignment of the higher-priority slots, with the per-view caches that make the assignment's
// many questions cheap (intercepts, passes, homes), and the partner and target of each slot's winner.

#include <optional>
#include <vector>

#include "unison/coordination/coord_params.hpp"
#include "unison/coordination/cost_model.hpp"
#include "unison/coordination/pass_search.hpp"
#include "unison/coordination/priority_list.hpp"
#include "unison/coordination/team_view.hpp"
#include "unison/formation/formation.hpp"

namespace unison::coordination {

class SlotCosts {
 public:
  /// Robots are indices into v.mates, slots into priority_list(v, phase, m, p).
  SlotCosts(const TeamView& v, const CostModel& m, const FormationSet& f, const CoordParams& p, Phase phase,
            std::optional<Unum> excluded, std::optional<Unum> only);
  [[nodiscard]] const std::vector<Slot>& slots() const { return slots_; }
  /// A lower bound of cost(r, a) for the branch and bound of greedy_assign_bounded.
  [[nodiscard]] double lower_bound(int ri, int a) const;
  /// [cycles] c(r, a) given `robot_of_slot` for the slots before a (kInfeasible when infeasible).
  double cost(int ri, int a, const std::vector<int>& robot_of_slot);
  /// Robot ri won slot a: keeps its partner and target (the cost re-evaluated, cheap on the caches).
  void record_winner(int ri, int a, const std::vector<int>& robot_of_slot);
  /// Keeps the partner of the last cost() query for slot a (the optimal assignment's receive_pass
  /// follows the pass the best holder would play).
  void keep_query_partner(int a) { partner_[static_cast<std::size_t>(a)] = q_partner_; }
  [[nodiscard]] const std::optional<Unum>& partner(int a) const {
    return partner_[static_cast<std::size_t>(a)];
  }
  [[nodiscard]] const std::optional<predictor::TargetState>& target(int a) const {
    return target_[static_cast<std::size_t>(a)];
  }

 private:
  const std::optional<CostModel::Intercept>& intercept_of(int r);
  const std::optional<PassChoice>& pass_of(int r);
  [[nodiscard]] std::vector<Vec2> assigned_targets(const std::vector<int>& robot_of_slot, int upto) const;
  [[nodiscard]] double bonus(const Mate& r, Task t) const;

  const TeamView& v_;
  const CostModel& m_;
  const FormationSet& f_;
  const CoordParams& p_;
  Phase phase_;
  std::vector<Slot> slots_;
  std::optional<Unum> excluded_;  ///< when set, ball handling is infeasible for this mate
  std::optional<Unum> only_;      ///< when set, ball handling is feasible for this mate alone
  // Per slot: the partner and target of the robot it went to (filled as the assignment proceeds).
  std::vector<std::optional<Unum>> partner_;
  std::vector<std::optional<predictor::TargetState>> target_;
  // The partner and target of the last cost() query.
  std::optional<Unum> q_partner_{};
  std::optional<predictor::TargetState> q_target_{};
  // Per robot: has the ball in this view, and the lazily computed intercept, pass and home.
  std::vector<char> holder_;
  std::vector<std::optional<CostModel::Intercept>> icpt_;
  std::vector<char> icpt_done_;
  std::vector<std::optional<PassChoice>> pass_;
  std::vector<char> pass_done_;
  std::vector<predictor::TargetState> home_target_;  // gohome / set_play target and cost
  std::vector<double> home_cost_;
  std::vector<char> home_done_;
};

}  // namespace unison::coordination
