#pragma once
// The team assignment of one view (paper eq. 1, 3 and 5): the priority list's slots given to the
// teammates by the greedy algorithm (eq. 3) or, as an option, the optimal assignment (eq. 1), with
// the cost c(r, a): infinite when infeasible, else the projector's cycles P(r, a) for r to reach
// the action's target state, around already-assigned teammates' targets (eq. 8), minus a small
// stability bonus when r keeps the task it executed last cycle. A pure function of (TeamView,
// CostModel, FormationSet, CoordParams), so that every agent given the same view computes the
// same assignment.

#include <optional>
#include <vector>

#include "unison/coordination/coord_params.hpp"
#include "unison/coordination/cost_model.hpp"
#include "unison/coordination/team_view.hpp"
#include "unison/formation/formation.hpp"

namespace unison::coordination {

/// One robot's part of an assignment.
struct Entry {
  Unum unum = 0;
  Task task = Task::NoOperation;
  std::optional<Unum> partner{};  ///< pass2player: receiver; receive_pass: passer
  std::optional<double> cost{};   ///< [cycles] c(r, a) used by the assignment
  std::optional<predictor::TargetState> target{};
};

struct TeamAssignment {
  Phase phase = Phase::Offense;
  std::vector<Entry> entries;  ///< one per teammate of the view, in the view's order
  double total = 0.0;          ///< [cycles] sum of the assigned costs
  [[nodiscard]] const Entry* of(Unum u) const;
  /// The teammates executing a ball-handling task.
  [[nodiscard]] std::vector<Unum> ball_handlers() const;
};

TeamAssignment assign_team(const TeamView& v, const CostModel& m, const FormationSet& f,
                           const CoordParams& p);
/// The same with one mate's ball-handling made infeasible (used to resolve a conflict found by
/// the mental simulation: that mate yields the ball to a teammate with a better claim).
TeamAssignment assign_team_excluding_ball(const TeamView& v, const CostModel& m, const FormationSet& f,
                                          const CoordParams& p, Unum excluded);
/// The same with ball handling feasible for `only` alone (the claimant keeping the ball).
TeamAssignment assign_team_ball_to(const TeamView& v, const CostModel& m, const FormationSet& f,
                                   const CoordParams& p, Unum only);

}  // namespace unison::coordination
