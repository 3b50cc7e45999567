#include "unison/coordination/team_assignment.hpp"

#include <algorithm>
#include <cmath>

#include "slot_costs.hpp"
#include "unison/coordination/assignment.hpp"
#include "unison/coordination/pitch_rules.hpp"
#include "unison/coordination/situation.hpp"

namespace unison::coordination {

const Entry* TeamAssignment::of(Unum u) const {
  for (const auto& e : entries)
    if (e.unum == u) return &e;
  return nullptr;
}

std::vector<Unum> TeamAssignment::ball_handlers() const {
  std::vector<Unum> out;
  for (const auto& e : entries)
    if (is_ball_handling(e.task)) out.push_back(e.unum);
  return out;
}

namespace {

/// Eq. 3, greedy: the callback is asked (r, a) for every idle r at slot a; when it moves on to the
/// next slot, the last slot's winner is recorded.
AssignResult assign_greedy(const TeamView& v, const CoordParams& p, SlotCosts& costs) {
  const int nr = static_cast<int>(v.mates.size());
  const int ns = static_cast<int>(costs.slots().size());
  int last_slot = -1;
  const auto cost_fn = [&](int r, int a, const std::vector<int>& ros) {
    if (a != last_slot && last_slot >= 0) {
      const int w = ros[static_cast<std::size_t>(last_slot)];
      if (w >= 0) costs.record_winner(w, last_slot, ros);
    }
    last_slot = a;
    return costs.cost(r, a, ros);
  };
  // Near ties on go2ball: last cycle's ball handler, then the lower number (assignment.hpp).
  const auto window = [&](int a, double least) {
    return costs.slots()[static_cast<std::size_t>(a)].task == Task::Go2Ball
               ? p.go2ball_tie_cycles + p.go2ball_tie_share * std::max(least, 0.0)
               : 0.0;
  };
  const auto preference = [&](int r, int /*a*/) {
    return is_ball_handling(v.mates[static_cast<std::size_t>(r)].previous) ? 0 : 1;
  };
  AssignResult res = greedy_assign_bounded(
      nr, ns, cost_fn, [&](int r, int a) { return costs.lower_bound(r, a); }, window, preference);
  // The last evaluated slot's winner.
  if (last_slot >= 0 && res.robot_of_slot[static_cast<std::size_t>(last_slot)] >= 0) {
    const std::vector<int> ros = res.robot_of_slot;
    costs.record_winner(ros[static_cast<std::size_t>(last_slot)], last_slot, ros);
  }
  return res;
}

/// Eq. 1: the full matrix with each slot evaluated given nothing assigned, except that
/// receive_pass follows the pass the best holder would play.
AssignResult assign_optimal(const TeamView& v, SlotCosts& costs) {
  const int nr = static_cast<int>(v.mates.size());
  const int ns = static_cast<int>(costs.slots().size());
  std::vector<int> none(static_cast<std::size_t>(ns), -1);
  for (int a = 0; a < ns; ++a) {
    if (costs.slots()[static_cast<std::size_t>(a)].task != Task::Pass2Player) continue;
    for (int r = 0; r < nr; ++r) {
      if (std::isfinite(costs.cost(r, a, none))) {
        none[static_cast<std::size_t>(a)] = r;
        costs.keep_query_partner(a);
        break;
      }
    }
  }
  std::vector<std::vector<double>> mat(static_cast<std::size_t>(nr),
                                       std::vector<double>(static_cast<std::size_t>(ns)));
  for (int r = 0; r < nr; ++r)
    for (int a = 0; a < ns; ++a)
      mat[static_cast<std::size_t>(r)][static_cast<std::size_t>(a)] = costs.cost(r, a, none);
  AssignResult res = optimal_assign(mat);
  for (int a = 0; a < ns; ++a) {
    const int w = res.robot_of_slot[static_cast<std::size_t>(a)];
    if (w >= 0) costs.record_winner(w, a, none);
  }
  return res;
}

TeamAssignment run(const TeamView& v_in, const CostModel& m, const FormationSet& f, const CoordParams& p,
                   std::optional<Unum> excluded, std::optional<Unum> only = std::nullopt) {
  // Teammates never observed are believed at their formation home, standing, facing the ball.
  TeamView v = v_in;
  for (auto& r : v.mates) {
    if (r.known) continue;
    r.state.pos = home_of(v, r, Phase::Offense, f, p);
    r.state.vel = {};
    r.state.body = (v.ball.pos - r.state.pos).dir();
  }
  Phase phase = classify_phase(v, m, p);
  // Our set play: once the kicker holds the ball and the others had time to position, the
  // kicker plays the offense list's ball actions (the restart kick).
  if (phase == Phase::OurSetPlay && v.setplay_elapsed >= p.setplay_wait) {
    for (const auto& r : v.mates)
      if (has_ball(v, r, m, p) && (!goalie_restart(v.mode, v.side, v.ball.pos) || r.goalie))
        phase = Phase::Offense;
  }
  SlotCosts costs(v, m, f, p, phase, excluded, only);
  const AssignResult res = p.method == Method::Greedy ? assign_greedy(v, p, costs) : assign_optimal(v, costs);
  TeamAssignment out;
  out.phase = phase;
  out.total = res.total;
  for (std::size_t r = 0; r < v.mates.size(); ++r) {
    Entry e;
    e.unum = v.mates[r].unum;
    const int a = res.slot_of_robot[r];
    if (a >= 0) {
      e.task = costs.slots()[static_cast<std::size_t>(a)].task;
      e.partner = costs.partner(a);
      e.target = costs.target(a);
      e.cost = res.cost_of_robot[r];
    }
    out.entries.push_back(e);
  }
  return out;
}

}  // namespace

TeamAssignment assign_team(const TeamView& v, const CostModel& m, const FormationSet& f,
                           const CoordParams& p) {
  return run(v, m, f, p, std::nullopt);
}

TeamAssignment assign_team_excluding_ball(const TeamView& v, const CostModel& m, const FormationSet& f,
                                          const CoordParams& p, Unum excluded) {
  return run(v, m, f, p, excluded);
}

TeamAssignment assign_team_ball_to(const TeamView& v, const CostModel& m, const FormationSet& f,
                                   const CoordParams& p, Unum only) {
  return run(v, m, f, p, std::nullopt, only);
}

}  // namespace unison::coordination
