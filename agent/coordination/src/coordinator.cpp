#include "unison/coordination/coordinator.hpp"

#include <algorithm>

namespace unison::coordination {
namespace {

bool same_inputs(const TeamView& a, const TeamView& b) {
  return a.ball_known == b.ball_known && a.ball == b.ball && a.ball_sigma == b.ball_sigma;
}

/// a's claim on the ball is better than b's (lower cost in the claimant's own view, then number).
bool better_claim(const Entry& a, const Entry& b) {
  const double ca = a.cost.value_or(1e9), cb = b.cost.value_or(1e9);
  return ca < cb || (ca == cb && a.unum < b.unum);
}

}  // namespace

TeamDecision simulate_team(const TeamView& own, std::span<const TeamView> mate_views, const CostModel& m,
                           const FormationSet& f, const CoordParams& p, bool always_recompute) {
  TeamDecision d;
  d.own = assign_team(own, m, f, p);
  d.phase = d.own.phase;
  const Unum me = own.viewer;
  if (const Entry* e = d.own.of(me)) d.mine = *e;
  d.mine.unum = me;
  // Each teammate's part, from its own (simulated) view.
  std::vector<Entry> sim;
  std::vector<TeamAssignment> sim_asg;
  for (const auto& mate : own.mates) {
    if (mate.unum == me) continue;
    const TeamView* vj = nullptr;
    for (const auto& v : mate_views)
      if (v.viewer == mate.unum) vj = &v;
    if (!vj || (!always_recompute && same_inputs(*vj, own))) {
      sim.push_back(d.own.of(mate.unum) ? *d.own.of(mate.unum) : Entry{mate.unum});
      sim_asg.push_back(d.own);
      continue;
    }
    ++d.views_computed;
    TeamAssignment a = assign_team(*vj, m, f, p);
    sim.push_back(a.of(mate.unum) ? *a.of(mate.unum) : Entry{mate.unum});
    sim_asg.push_back(std::move(a));
  }
  // Conflicts on the ball, seen through the simulation.
  if (d.mine.task == Task::Go2Ball) {
    for (const auto& e : sim) {
      if (is_ball_handling(e.task) && better_claim(e, d.mine)) {
        const TeamAssignment a = assign_team_excluding_ball(own, m, f, p, me);
        if (const Entry* x = a.of(me)) d.mine = *x;
        d.yielded = true;
        break;
      }
    }
  }
  if (!is_ball_handling(d.mine.task) && own.mode == PlayMode::PlayOn && d.mine.task != Task::GetUnstuck) {
    bool anyone = false;
    for (const auto& e : sim) anyone = anyone || is_ball_handling(e.task);
    if (!anyone) {
      for (const auto& a : sim_asg) {
        if (const Entry* x = a.of(me); x && x->task == Task::Go2Ball) {
          d.mine = *x;
          d.took_over = true;
          break;
        }
      }
    }
  }
  d.team.push_back(d.mine);
  for (auto& e : sim) d.team.push_back(e);
  std::sort(d.team.begin(), d.team.end(), [](const Entry& a, const Entry& b) { return a.unum < b.unum; });
  return d;
}

Coordinator::Coordinator(const FormationSet& formations, predictor::Projector projector,
                         std::optional<predictor::Dynamics> dynamics, CoordParams params, StuckParams stuck,
                         DeadParams dead)
    : formations_(formations),
      projector_(std::move(projector)),
      dynamics_(std::move(dynamics)),
      params_(params),
      stuck_(stuck),
      dead_(dead) {}

TeamDecision Coordinator::decide(const WorldModel& wm, bool comm) {
  const Unum me = wm.unum();
  // 1. Stuck (Δ on the command sent last cycle) and dead teammates.
  if (dynamics_ && sent_state_ && sent_body_ && sent_time_ == wm.time() - 1 && wm.play_mode() == PlayMode::PlayOn) {
    stuck_.update(*dynamics_, *sent_state_, sent_effort_, sent_body_, predictor::MotionState::of(wm.self().state),
                  wm.my_type());
  }
  if (wm.play_mode() != PlayMode::PlayOn) stuck_.reset();
  dead_.update(wm, comm);
  for (Unum u = 1; u <= kMaxPlayers; ++u) {
    const auto iu = static_cast<std::size_t>(u);
    mem_.dead[iu] = u != me && dead_.dead(u);
    if (u == me) {
      mem_.stuck[iu] = stuck_.stuck();
    } else {
      const auto& h = wm.heard(u);
      mem_.stuck[iu] = comm && h && h->say && h->say->stuck && wm.time() - h->time <= 30;
    }
  }
  if (wm.play_mode() != last_mode_) {
    last_mode_ = wm.play_mode();
    mode_start_ = wm.time();
  }
  mem_.setplay_elapsed = static_cast<int>(wm.time() - mode_start_);
  // 2.-4. Views, assignments, own part.
  const TeamView own = build_own_view(wm, mem_, params_.view);
  std::vector<TeamView> views;
  views.reserve(own.mates.size());
  for (const auto& m : own.mates)
    if (m.unum != me) views.push_back(build_teammate_view(own, wm, m.unum, comm, params_.view));
  const CostModel cm(projector_, wm.sim_params());
  TeamDecision d = simulate_team(own, views, cm, formations_, params_);
  // The team assignment is next cycle's "current task" of everyone (stability bonus).
  mem_.previous.fill(Task::NoOperation);
  mem_.previous_partner.fill(std::nullopt);
  mem_.previous_target.fill(std::nullopt);
  for (const auto& e : d.team) {
    mem_.previous[static_cast<std::size_t>(e.unum)] = e.task;
    mem_.previous_partner[static_cast<std::size_t>(e.unum)] = e.partner;
    if (e.target) mem_.previous_target[static_cast<std::size_t>(e.unum)] = e.target->pos;
  }
  return d;
}

void Coordinator::note_sent(const WorldModel& wm, const std::optional<BodyCommand>& body) {
  sent_state_ = predictor::MotionState::of(wm.self().state);
  sent_effort_ = wm.self().state.effort;
  sent_body_ = body;
  sent_time_ = wm.time();
}

}  // namespace unison::coordination
