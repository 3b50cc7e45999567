#include "slot_costs.hpp"

#include <algorithm>

#include "unison/coordination/assignment.hpp"
#include "unison/coordination/feasibility.hpp"
#include "unison/coordination/situation.hpp"
#include "unison/skills/skills.hpp"
#include "view_frame.hpp"

namespace unison::coordination {

using predictor::TargetState;

SlotCosts::SlotCosts(const TeamView& v, const CostModel& m, const FormationSet& f, const CoordParams& p,
                     Phase phase, std::optional<Unum> excluded, std::optional<Unum> only)
    : v_(v),
      m_(m),
      f_(f),
      p_(p),
      phase_(phase),
      slots_(priority_list(v, phase, m, p)),
      excluded_(excluded),
      only_(only) {
  partner_.resize(slots_.size());
  target_.resize(slots_.size());
  for (const auto& r : v_.mates) holder_.push_back(has_ball(v_, r, m_, p_) ? 1 : 0);
  icpt_.resize(v_.mates.size());
  icpt_done_.assign(v_.mates.size(), 0);
  pass_.resize(v_.mates.size());
  pass_done_.assign(v_.mates.size(), 0);
  home_target_.resize(v_.mates.size());
  home_cost_.assign(v_.mates.size(), 0.0);
  home_done_.assign(v_.mates.size(), 0);
}

// Each player is judged with its own believed body (docs/coordination-notes.md: intercept bodies).
const std::optional<CostModel::Intercept>& SlotCosts::intercept_of(int r) {
  const auto i = static_cast<std::size_t>(r);
  if (!icpt_done_[i]) {
    icpt_[i] = m_.intercept(v_.mates[i], v_.ball, p_.intercept_horizon);
    icpt_done_[i] = 1;
  }
  return icpt_[i];
}

const std::optional<PassChoice>& SlotCosts::pass_of(int r) {
  const auto i = static_cast<std::size_t>(r);
  if (!pass_done_[i]) {
    pass_[i] = best_pass(v_, v_.mates[i], m_, p_);
    pass_done_[i] = 1;
  }
  return pass_[i];
}

std::vector<Vec2> SlotCosts::assigned_targets(const std::vector<int>& robot_of_slot, int upto) const {
  std::vector<Vec2> out;
  for (int a = 0; a < upto; ++a)
    if (robot_of_slot[static_cast<std::size_t>(a)] >= 0 && target_[static_cast<std::size_t>(a)])
      out.push_back(target_[static_cast<std::size_t>(a)]->pos);
  return out;
}

double SlotCosts::bonus(const Mate& r, Task t) const {
  if (r.previous != t) return 0.0;
  return is_ball_handling(t) || t == Task::ReceivePass ? p_.stability_bonus : p_.home_stability_bonus;
}

void SlotCosts::record_winner(int ri, int a, const std::vector<int>& robot_of_slot) {
  cost(ri, a, robot_of_slot);
  partner_[static_cast<std::size_t>(a)] = q_partner_;
  target_[static_cast<std::size_t>(a)] = q_target_;
}

double SlotCosts::lower_bound(int ri, int a) const {
  const Mate& r = v_.mates[static_cast<std::size_t>(ri)];
  const Slot& s = slots_[static_cast<std::size_t>(a)];
  if (r.stuck && s.task != Task::GetUnstuck) return kInfeasible;
  constexpr double kNone = -kInfeasible;
  switch (s.task) {
    case Task::Go2Ball:
      return m_.intercept_lower_bound(r, v_.ball, p_.intercept_horizon) - m_.params().bound_margin -
             bonus(r, s.task);
    case Task::Offer4Pass:
    case Task::Block:
    case Task::Mark:
      if (!s.target || !feasible_field_task(r)) return kInfeasible;
      return m_.move_lower_bound(r, s.target->pos) - m_.params().bound_margin - bonus(r, s.task);
    default: return kNone;
  }
}

double SlotCosts::cost(int ri, int a, const std::vector<int>& robot_of_slot) {
  q_partner_.reset();
  q_target_.reset();
  const Mate& r = v_.mates[static_cast<std::size_t>(ri)];
  const Slot& s = slots_[static_cast<std::size_t>(a)];
  if (r.frozen) return kInfeasible;  // a tackling robot can do nothing: no_operation
  if (s.task == Task::GetUnstuck) return feasible_get_unstuck(r) ? 0.0 : kInfeasible;
  if (r.stuck) return kInfeasible;  // F(r, a) = false for all a but get_unstuck
  // Only one robot plays the ball: a ball action already given makes the others infeasible.
  bool ball_assigned = false;
  for (int b = 0; b < a; ++b)
    if (robot_of_slot[static_cast<std::size_t>(b)] >= 0 &&
        needs_ball(slots_[static_cast<std::size_t>(b)].task))
      ball_assigned = true;
  // Our restart kicker may not touch the ball again once it left it (free_kick_fault), nor run
  // to it while it is still at its foot (a dash ends the compound kick).
  const bool barred = excluded_ == r.unum || (only_ && *only_ != r.unum) || r.restart == RestartKick::Done;
  const bool holds = holder_[static_cast<std::size_t>(ri)] != 0 && !barred && !ball_assigned;
  // A teammate that said it passes does not shoot, dribble or clear in this view.
  const bool said_pass = r.unum != v_.viewer && r.claim && r.claim->pass_to && r.claim->age == 0;
  const auto at_ball = [&] {
    q_target_ = stand_at(v_.ball.pos, opp_goal(v_));
    return std::max(0.0, m_.cycles(r, *q_target_) - bonus(r, s.task));
  };
  double c = kInfeasible;
  switch (s.task) {
    case Task::Shoot2Goal:
      if (holds && !said_pass && feasible_shoot(v_, r, m_, p_)) c = at_ball();
      break;
    case Task::Pass2Player:
      if (holds) {
        if (const auto& pc = pass_of(ri)) {
          c = at_ball();
          q_partner_ = pc->receiver;
          q_target_ = stand_at(pc->point, pc->point + (pc->point - v_.ball.pos));  // where the ball goes
        }
      }
      break;
    case Task::Dribble:
      if (holds && !said_pass && feasible_dribble(v_, r, m_, p_)) {
        c = at_ball();
        const Vec2 ahead = to_global(
            v_, clamp_to_field(to_own(v_, r.state.pos) + Vec2{p_.dribble_step, 0.0}, p_.dribble_inside));
        q_target_ = stand_at(ahead, opp_goal(v_));
      }
      break;
    case Task::ClearBall:
      if (holds && !said_pass && feasible_clear(v_, r, m_)) c = at_ball();
      break;
    case Task::Go2Ball: {
      if (barred || r.restart != RestartKick::None) break;
      const auto& ic = intercept_of(ri);
      if (!ic || !feasible_go2ball(v_, r, ball_assigned, phase_, ic->point)) break;
      q_target_ = stand_at(ic->point, opp_goal(v_));
      c = std::max(0.0, ic->cycles - bonus(r, s.task));
      break;
    }
    case Task::ReceivePass: {
      // Feasible only for the receiver the assigned passer chose.
      for (int b = 0; b < a; ++b) {
        if (slots_[static_cast<std::size_t>(b)].task != Task::Pass2Player) continue;
        const int passer = robot_of_slot[static_cast<std::size_t>(b)];
        if (passer < 0 || partner_[static_cast<std::size_t>(b)] != r.unum) continue;
        q_partner_ = v_.mates[static_cast<std::size_t>(passer)].unum;
        q_target_ = stand_at(r.state.pos, v_.ball.pos);
        c = std::max(0.0,
                     m_.cycles_avoiding(r, *q_target_, assigned_targets(robot_of_slot, a), p_.detour_radius) -
                         bonus(r, s.task));
      }
      break;
    }
    case Task::Offer4Pass:
    case Task::Block:
    case Task::Mark:
      if (feasible_field_task(r) && s.target) {
        q_target_ = s.target;
        c = m_.cycles_avoiding(r, *q_target_, assigned_targets(robot_of_slot, a), p_.detour_radius);
        c = std::max(0.0, c - bonus(r, s.task));
      }
      break;
    case Task::GoHome:
    case Task::SetPlay:
      if (feasible_field_task(r)) {
        // Every gohome slot means "r to its own home": the cost of r is the same for all of
        // them, so it is computed once, around the targets of the actions before the first
        // gohome slot (the gohome targets are the robots' own homes, which do not meet).
        const auto i = static_cast<std::size_t>(ri);
        if (!home_done_[i]) {
          int first = a;
          while (first > 0 && (slots_[static_cast<std::size_t>(first - 1)].task == s.task)) --first;
          home_target_[i] = stand_at(home_of(v_, r, phase_, f_, p_), v_.ball.pos);
          home_cost_[i] = m_.cycles_avoiding(r, home_target_[i], assigned_targets(robot_of_slot, first),
                                             p_.detour_radius);
          home_done_[i] = 1;
        }
        q_target_ = home_target_[i];
        c = std::max(0.0, home_cost_[i] - bonus(r, s.task));
      }
      break;
    case Task::Goalie:
      if (feasible_goalie(r)) {
        q_target_ = stand_at(skills::goalie_position(v_.ball.pos, v_.side), v_.ball.pos);
        c = m_.cycles(r, *q_target_);
      }
      break;
    case Task::NoOperation:
    case Task::GetUnstuck: break;
  }
  return c;
}

}  // namespace unison::coordination
